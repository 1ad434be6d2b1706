<launch>
  <!-- The whole stack: simulator, stride model, SBMPO planner, SBMPC tracker (move_base action),
       optionally rviz and a rosbag recorder (docs/navigation.md).
       roslaunch llama_experiments navigate.launch scenario:=gap cost:=energy auto_goal:=true -->
  <arg name="scenario" default="gap" doc="a bundled scenario name (gap, scattered) or a scenario file path"/>
  <arg name="cost" default="energy" doc="energy or distance"/>
  <arg name="rviz" default="false"/>
  <arg name="record" default="false" doc="record strides, odometry, tf, map, plans, executed path and sim status"/>
  <arg name="bag" default="/tmp/llama_navigation.bag" doc="with record: the bag file (absolute path)"/>
  <arg name="auto_goal" default="false" doc="send the scenario's goal to the move_base action once everything is up"/>
  <arg name="real_time_factor" default="1.0" doc="simulator pace: 1 = wall clock, 0 = as fast as possible"/>
  <arg name="result_file" default="" doc="write the goal's result JSON here; the launch then ends"/>
  <arg name="lockstep" default="true" doc="the simulator waits at each stride boundary for the tracker's command"/>
  <arg name="model_file" default="$(find stride_model)/models/default.json" doc="stride model"/>
  <arg name="planner_params" default="$(find sbmpo_planner)/config/sbmpo.yaml" doc="planner parameters (PlannerParams YAML)"/>
  <arg name="tracker_params" default="$(find sbmpo_planner)/config/sbmpc_tracker.yaml" doc="tracker parameters (TrackerParams YAML)"/>

  <arg name="scenario_file" value="$(eval arg('scenario') if '/' in arg('scenario') else find('sbmpo_planner') + '/scenarios/' + arg('scenario') + '.yaml')"/>
  <arg name="tracker_required" value="$(eval arg('result_file') != '')"/>

  <include file="$(find llama_bullet_sim)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario_file)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="wait_for_command" value="true"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
  </include>

  <node pkg="stride_model" type="stride_model_node" name="stride_model" output="screen">
    <param name="model_path" value="$(arg model_file)"/>
  </node>

  <node pkg="sbmpo_planner" type="sbmpo_planner_node" name="sbmpo_planner" output="screen">
    <rosparam file="$(arg planner_params)" command="load"/>
    <param name="cost" value="$(arg cost)"/>
    <param name="model_file" value="$(arg model_file)"/>
  </node>

  <node pkg="sbmpo_planner" type="sbmpc_tracker_node" name="sbmpc_tracker" output="screen"
        required="$(arg tracker_required)">
    <param name="cost" value="$(arg cost)"/>
    <param name="model_file" value="$(arg model_file)"/>
    <param name="params_file" value="$(arg planner_params)"/>
    <param name="tracker_params_file" value="$(arg tracker_params)"/>
    <param name="scenario_file" value="$(arg scenario_file)"/>
    <param name="auto_goal" value="$(arg auto_goal)"/>
    <param name="result_file" value="$(arg result_file)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find llama_description)/rviz/llama.rviz"/>

  <node if="$(arg record)" pkg="rosbag" type="record" name="record" output="screen"
        args="--output-name=$(arg bag) /llama/stride /odom /tf /tf_static /map /llama/obstacles /sbmpo_planner/plan /sbmpo_planner/stride_plan /sbmpc_tracker/executed_path /llama/sim_status"/>
</launch>
