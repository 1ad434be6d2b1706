<?xml version="1.0"?>
<package format="2">
  <name>llama_description</name>
  <version>0.1.0</version>
  <description>URDF of the LLAMA quadruped, its Table I motor and contact parameters, rviz configs.</description>
  <maintainer email="dev@llama-nav.example">LLAMA navigation developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>eigen</depend>
  <depend>urdfdom</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>gtest</test_depend>
</package>
