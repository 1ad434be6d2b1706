<launch>
  <!-- LLAMA in the simulator driven from geometry_msgs/Twist on /cmd_vel (docs/teleop.md):
       the simulator standing until the first command, and twist_to_gait.
       roslaunch llama_experiments teleop.launch rviz:=true
       rostopic pub -r 10 /cmd_vel geometry_msgs/Twist '{linear: {x: 1.0}, angular: {z: 0.2}}' -->
  <arg name="scenario" default="" doc="a bundled scenario name (gap, scattered), a scenario file path, or empty for open ground"/>
  <arg name="rviz" default="false"/>
  <arg name="real_time_factor" default="1.0" doc="simulator pace: 1 = wall clock (for a person at the keys), 0 = as fast as possible"/>
  <arg name="config" default="$(find llama_controller)/config/teleop.yaml" doc="twist to gait coefficients"/>
  <arg name="timeout" default="0.5" doc="seconds of sim time without a twist after which the robot stands"/>

  <arg name="scenario_file" value="$(eval '' if arg('scenario') == '' else arg('scenario') if '/' in arg('scenario') else find('sbmpo_planner') + '/scenarios/' + arg('scenario') + '.yaml')"/>

  <include file="$(find llama_bullet_sim)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario_file)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="wait_for_command" value="true"/>
    <arg name="lockstep" value="false"/>
  </include>

  <node pkg="llama_experiments" type="twist_to_gait" name="twist_to_gait" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="timeout" value="$(arg timeout)"/>
  </node>
</launch>
