<!-- The stride model service node: ~predict (llama_msgs/PredictStride, every gait), ~reload (std_srvs/Trigger). -->
<launch>
  <arg name="model_path" default="$(find stride_model)/models/default.json" doc="the trot's model"/>
  <arg name="turn_model_path" default="$(find stride_model)/models/turn.json"/>
  <arg name="sidestep_model_path" default="$(find stride_model)/models/sidestep.json"/>
  <node pkg="stride_model" type="stride_model_node" name="stride_model" output="screen">
    <param name="model_path" value="$(arg model_path)"/>
    <param name="turn_model_path" value="$(arg turn_model_path)"/>
    <param name="sidestep_model_path" value="$(arg sidestep_model_path)"/>
  </node>
</launch>
