<?xml version="1.0"?>
<package format="2">
  <name>sbmpo_planner</name>
  <version>0.1.0</version>
  <description>SBMPO global planner (LPA*, energy and distance costs, nav_core-like plugin) and the SBMPC tracker.</description>
  <maintainer email="dev@llama-nav.example">LLAMA navigation developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>llama_description</depend>
  <depend>llama_world</depend>
  <depend>llama_msgs</depend>
  <depend>stride_model</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>pluginlib</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>
  <build_depend>cli11</build_depend>
  <build_depend>benchmark</build_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <export>
    <sbmpo_planner plugin="${prefix}/sbmpo_planner_plugins.xml"/>
  </export>
</package>
