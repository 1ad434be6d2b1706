<?xml version="1.0"?>
<package format="2">
  <name>llama_experiments</name>
  <version>0.1.0</version>
  <description>Experiments and tools above the LLAMA algorithms: the launched stack (navigate.launch), headless
    runs (llama_sim_run, open loop or with the SBMPC tracker), stride collection (collect), gait calibration,
    sweeps and optimisation (gait_eval, gait_sweep, gait_optimize), teleoperation from cmd_vel (twist_to_gait,
    teleop.launch) and the OMPL comparison.</description>
  <maintainer email="dev@llama-nav.example">LLAMA navigation developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>geometry_msgs</depend>               <!-- twist_to_gait: cmd_vel -->
  <depend>llama_description</depend>
  <depend>llama_world</depend>
  <depend>llama_msgs</depend>
  <depend>llama_controller</depend>
  <depend>llama_bullet_sim</depend>
  <depend>stride_model</depend>
  <depend>sbmpo_planner</depend>
  <depend>eigen</depend>
  <depend>nlohmann-json-dev</depend>
  <depend>libnlopt-cxx-dev</depend>              <!-- gait_optimize (Nelder-Mead) -->
  <build_depend>cli11</build_depend>
  <build_depend>ompl</build_depend>
  <exec_depend>python3-matplotlib</exec_depend>  <!-- plot_gait_sweep.py -->
  <exec_depend>rviz</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosnode</test_depend>
</package>
