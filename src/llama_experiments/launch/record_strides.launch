<!-- Records the strides of any live run for retraining:
       roslaunch llama_experiments record_strides.launch bag:=/tmp/strides.bag
     then train on it with the stride_model train tool (bag option). -->
<launch>
  <arg name="bag" default="$(env HOME)/llama_strides.bag" doc="output bag path"/>
  <arg name="topic" default="/llama/stride" doc="StrideReport topic to record"/>
  <node pkg="rosbag" type="record" name="record_strides" output="screen"
        args="--output-name=$(arg bag) $(arg topic)"/>
</launch>
