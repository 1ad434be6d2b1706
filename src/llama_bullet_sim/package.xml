<?xml version="1.0"?>
<package format="2">
  <name>llama_bullet_sim</name>
  <version>0.1.0</version>
  <description>Bullet simulator of LLAMA: DC motors (Eq. 3, 4), Hunt-Crossley contact, Coulomb friction, obstacles, sim node, llama_sim_run.</description>
  <maintainer email="dev@llama-nav.example">LLAMA navigation developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>llama_description</depend>
  <depend>llama_world</depend>
  <depend>llama_controller</depend>
  <depend>llama_msgs</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>eigen</depend>
  <depend>urdfdom</depend>
  <depend>yaml-cpp</depend>
  <depend>bullet</depend>
  <depend>nlohmann-json</depend>
  <build_depend>benchmark</build_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
</package>
