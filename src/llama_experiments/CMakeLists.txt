cmake_minimum_required(VERSION 3.16)
project(llama_experiments)

set(ROS_COMPONENTS roscpp rosbag geometry_msgs llama_description llama_world llama_msgs llama_controller llama_bullet_sim
  stride_model sbmpo_planner)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})
find_package(Eigen3 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT_CXX REQUIRED IMPORTED_TARGET nlopt_cxx)
llama_default_build_settings()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES llama_experiments_core
  CATKIN_DEPENDS ${ROS_COMPONENTS}
)

set(SHARE_DIR "${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}")
set(BIN_DIR "${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}")

# ROS-free core: gait experiments, the simulator as a stride source, the SBMPC tracker as the
# simulator's PlanFollower. The one place that links the simulator and the planner together.
llama_core_libraries(CORE_DEPS llama_description llama_world llama_controller llama_bullet_sim stride_model sbmpo_planner)
add_library(llama_experiments_core src/gait_experiment.cpp src/sim_stride_source.cpp src/sbmpc_follower.cpp)
target_include_directories(llama_experiments_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(llama_experiments_core SYSTEM PUBLIC ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})
target_link_libraries(llama_experiments_core PUBLIC ${CORE_DEPS} nlohmann_json::nlohmann_json Threads::Threads)

# Tools (rosrun llama_experiments <tool>).
add_executable(gait_eval src/tools/gait_eval.cpp)
add_executable(gait_sweep src/tools/gait_sweep.cpp)
add_executable(gait_optimize src/tools/gait_optimize.cpp)
foreach(tool gait_eval gait_sweep gait_optimize)
  target_link_libraries(${tool} llama_experiments_core CLI11::CLI11)
endforeach()
# NLopt stays out of the core: only the optimiser links it.
target_link_libraries(gait_optimize PkgConfig::NLOPT_CXX)
add_executable(llama_sim_run src/tools/llama_sim_run.cpp)
target_link_libraries(llama_sim_run llama_experiments_core ${catkin_LIBRARIES} CLI11::CLI11)
add_dependencies(llama_sim_run ${catkin_EXPORTED_TARGETS})
add_executable(llama_experiments_collect src/tools/collect_main.cpp)
set_target_properties(llama_experiments_collect PROPERTIES OUTPUT_NAME collect)
target_link_libraries(llama_experiments_collect llama_experiments_core ${catkin_LIBRARIES} CLI11::CLI11)
target_compile_definitions(llama_experiments_collect PRIVATE LLAMA_EXPERIMENTS_SHARE_DIR="${SHARE_DIR}")
# The OMPL peer comparison (docs/planner.md).
find_package(ompl REQUIRED)
add_executable(ompl_compare bench/ompl_compare.cpp)
target_include_directories(ompl_compare SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(ompl_compare llama_experiments_core ${OMPL_LIBRARIES} CLI11::CLI11)

# Teleoperation: cmd_vel (geometry_msgs/Twist) to gait commands (docs/teleop.md).
add_executable(twist_to_gait src/ros/twist_to_gait_node.cpp src/ros/twist_to_gait_ros.cpp)
target_include_directories(twist_to_gait PRIVATE include)
target_include_directories(twist_to_gait SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(twist_to_gait ${catkin_LIBRARIES})
add_dependencies(twist_to_gait ${catkin_EXPORTED_TARGETS})

install(TARGETS llama_experiments_core gait_eval gait_sweep gait_optimize llama_sim_run llama_experiments_collect
  ompl_compare twist_to_gait
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/llama_experiments/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# gait_sweep runs the plot script from its own directory.
catkin_install_python(PROGRAMS scripts/plot_gait_sweep.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS scripts/make_provisional_model.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_gait_experiment test/test_gait_experiment.cpp test/test_gaits.cpp)
  target_link_libraries(test_gait_experiment llama_experiments_core gtest_main)
  add_dependencies(test_gait_experiment gait_optimize gait_sweep)
  target_compile_definitions(test_gait_experiment PRIVATE
    GAIT_OPTIMIZE="$<TARGET_FILE:gait_optimize>"
    GAIT_SWEEP="$<TARGET_FILE:gait_sweep>"
    PLOT_GAIT_SWEEP="${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_gait_sweep.py")
  # The simulator as a stride source, and the committed default model against it.
  catkin_add_gtest(test_sim_stride_source test/test_sim_stride_source.cpp)
  target_link_libraries(test_sim_stride_source llama_experiments_core gtest_main)
  # The installed collect tool, alone and before stride_model's train and predict.
  catkin_add_gtest(test_collect_tool test/test_collect_tool.cpp)
  target_link_libraries(test_collect_tool llama_experiments_core gtest_main)
  target_compile_definitions(test_collect_tool PRIVATE LLAMA_EXPERIMENTS_BIN_DIR="${BIN_DIR}")

  # The tracker node with the simulator and the planner node (rostest).
  find_package(rostest REQUIRED)
  foreach(t tracker_node tracker_unheard tracker_map_wait tracker_sim_killed)
    add_rostest_gtest(test_${t} test/ros/${t}.test test/ros/test_${t}.cpp)
    target_link_libraries(test_${t} ${catkin_LIBRARIES})
    target_include_directories(test_${t} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    add_dependencies(test_${t} ${catkin_EXPORTED_TARGETS})
  endforeach()
  # The twist_to_gait node driving the simulator (rostest).
  add_rostest_gtest(test_twist_to_gait test/ros/twist_to_gait.test test/ros/test_twist_to_gait.cpp)
  target_link_libraries(test_twist_to_gait ${catkin_LIBRARIES})
  target_include_directories(test_twist_to_gait SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_twist_to_gait ${catkin_EXPORTED_TARGETS} twist_to_gait)
endif()
