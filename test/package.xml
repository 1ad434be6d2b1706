<?xml version="1.0"?>
<package format="2">
  <name>llama_system_tests</name>
  <version>0.1.0</version>
  <description>System-level rostest suites of the LLAMA navigation stack, and the main job's tools
    (navigation runs through navigate.launch, the results tables and figures).</description>
  <maintainer email="dev@llama-nav.example">LLAMA navigation developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>llama_description</depend>
  <exec_depend>llama_experiments</exec_depend>
  <exec_depend>llama_bullet_sim</exec_depend>
  <exec_depend>sbmpo_planner</exec_depend>
  <exec_depend>stride_model</exec_depend>
  <exec_depend>llama_msgs</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rospack</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
</package>
