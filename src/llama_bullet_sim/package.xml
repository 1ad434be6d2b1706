<?xml version="1.0"?>
<package format="2">
  <name>llama_bullet_sim</name>
  <version>0.1.0</version>
  <description>Bullet simulator of LLAMA: DC motors (Eq. 3, 4), Hunt-Crossley contact, Coulomb friction, obstacles, sim node.</description>
  <maintainer email="dev@llama-nav.example">LLAMA navigation developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>llama_description</depend>
  <depend>llama_controller</depend>
  <depend>llama_msgs</depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
</package>
