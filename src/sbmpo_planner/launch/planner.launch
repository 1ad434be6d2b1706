<launch>
  <!-- The SBMPO global planner node: plans on /map, serves ~make_plan and ~make_stride_plan. -->
  <arg name="cost" default="energy"/>
  <arg name="model_file" default=""/>
  <arg name="params" default="$(find sbmpo_planner)/config/sbmpo.yaml"/>
  <node pkg="sbmpo_planner" type="sbmpo_planner_node" name="sbmpo_planner" output="screen">
    <rosparam file="$(arg params)" command="load"/>
    <param name="cost" value="$(arg cost)"/>
    <param name="model_file" value="$(arg model_file)"/>
  </node>
</launch>
