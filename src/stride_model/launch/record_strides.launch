<!-- Records the strides of any live run for retraining:
       roslaunch stride_model record_strides.launch bag:=/tmp/strides.bag
     then `rosrun stride_model train --bag /tmp/strides.bag ...`. -->
<launch>
  <arg name="bag" default="$(env HOME)/llama_strides.bag" doc="output bag path"/>
  <arg name="topic" default="/llama/stride"/>
  <node pkg="rosbag" type="record" name="record_strides" output="screen"
        args="--output-name=$(arg bag) $(arg topic)"/>
</launch>
