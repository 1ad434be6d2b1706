<?xml version="1.0"?>
<package format="2">
  <name>llama_system_tests</name>
  <version>0.1.0</version>
  <description>System-level rostest suites of the LLAMA navigation stack.</description>
  <maintainer email="dev@llama-nav.example">LLAMA navigation developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>llama_description</depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <exec_depend>robot_state_publisher</exec_depend>
</package>
