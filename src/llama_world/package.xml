<?xml version="1.0"?>
<package format="2">
  <name>llama_world</name>
  <version>0.1.0</version>
  <description>The types every layer of the LLAMA stack shares, ROS-free: poses, goal regions, gait commands,
    stride records, occupancy grids, scenarios and map_server maps, plan files; and their one conversion to
    and from each ROS message.</description>
  <maintainer email="dev@llama-nav.example">LLAMA navigation developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>llama_description</depend>
  <depend>llama_msgs</depend>
  <depend>roscpp</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>
  <test_depend>gtest</test_depend>
</package>
