<!-- The stride model service node: ~predict (llama_msgs/PredictStride), ~reload (std_srvs/Trigger). -->
<launch>
  <arg name="model_path" default="$(find stride_model)/models/default.json"/>
  <node pkg="stride_model" type="stride_model_node" name="stride_model" output="screen">
    <param name="model_path" value="$(arg model_path)"/>
  </node>
</launch>
