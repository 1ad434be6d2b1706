<launch>
  <!-- LLAMA in the Bullet simulator: the sim node (physics + trot controller),
       robot_state_publisher for the leg frames, optionally rviz. -->
  <arg name="scenario" default="" doc="scenario file; empty = open ground"/>
  <arg name="rviz" default="false"/>
  <arg name="real_time_factor" default="1.0" doc="1 = wall-clock pace, 0 = as fast as possible"/>
  <arg name="controller" default="trot" doc="trot or stand"/>
  <arg name="wait_for_command" default="false" doc="stand until the first GaitCommand (f = 0 stands again)"/>
  <arg name="lockstep" default="false" doc="after each stride boundary wait for the command of the next stride"/>
  <arg name="lockstep_timeout" default="5.0" doc="wall-clock seconds a lockstep boundary waits at most (a loaded machine may delay the command)"/>

  <param name="use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(find llama_description)/urdf/llama.urdf"/>

  <node pkg="llama_bullet_sim" type="llama_sim_node" name="llama_sim" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="controller" value="$(arg controller)"/>
    <param name="wait_for_command" value="$(arg wait_for_command)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
  </node>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="50"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find llama_description)/rviz/llama.rviz"/>
</launch>
