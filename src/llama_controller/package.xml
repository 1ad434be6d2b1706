<?xml version="1.0"?>
<package format="2">
  <name>llama_controller</name>
  <version>0.1.0</version>
  <description>Trot controller of LLAMA: virtual RRP leg PD, 3-point toe trajectory, Table II gait.</description>
  <maintainer email="dev@llama-nav.example">LLAMA navigation developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>llama_description</depend>
  <depend>llama_world</depend>
  <depend>llama_msgs</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <build_depend>cli11</build_depend>
  <test_depend>urdfdom</test_depend>
  <test_depend>benchmark</test_depend>
  <test_depend>gtest</test_depend>
</package>
