<?xml version="1.0"?>
<package format="2">
  <name>stride_model</name>
  <version>0.1.0</version>
  <description>Stride model of LLAMA: strides in rosbags, an Eigen MLP trained by Levenberg-Marquardt, the model node.</description>
  <maintainer email="dev@llama-nav.example">LLAMA navigation developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosbag_storage</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>llama_msgs</depend>
  <depend>llama_description</depend>
  <depend>llama_world</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>
  <build_depend>cli11</build_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>benchmark</test_depend>
</package>
