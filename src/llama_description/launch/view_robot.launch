<launch>
  <!-- Publishes LLAMA's URDF and its tf tree; optionally shows it in rviz.
       Without a joint state source the legs stand at the nominal pose from a
       latched /joint_states published by the stand publisher below. -->
  <arg name="rviz" default="false"/>
  <arg name="rviz_config" default="$(find llama_description)/rviz/llama.rviz"/>
  <param name="robot_description" textfile="$(find llama_description)/urdf/llama.urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="50"/>
  </node>
  <node pkg="llama_description" type="nominal_joint_state_publisher" name="nominal_joint_states"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config) -f base_link"/>
</launch>
