cmake_minimum_required(VERSION 3.16)
project(llama_controller)

find_package(catkin REQUIRED COMPONENTS roscpp llama_description llama_world llama_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(benchmark QUIET)
llama_default_build_settings()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES llama_controller_core llama_controller_ros
  CATKIN_DEPENDS roscpp llama_description llama_world llama_msgs
  DEPENDS EIGEN3
)

# ROS-free core: leg kinematics, virtual PD, toe trajectory, stride schedule,
# gait parameters, the trot controller, the twist → gait command mapping of teleoperation.
llama_core_libraries(CORE_DEPS llama_description llama_world)
add_library(llama_controller_core
  src/leg_kinematics.cpp src/toe_trajectory.cpp src/trot_schedule.cpp src/gait_params.cpp
  src/trot_controller.cpp src/gait_analysis.cpp src/twist_gait_params.cpp src/twist_gait.cpp
  src/teleop_schedule.cpp)
target_include_directories(llama_controller_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> ${EIGEN3_INCLUDE_DIRS})
target_include_directories(llama_controller_core SYSTEM PUBLIC ${llama_description_INCLUDE_DIRS} ${llama_world_INCLUDE_DIRS})
target_link_libraries(llama_controller_core PUBLIC ${CORE_DEPS} yaml-cpp)
# Data files resolve from the install share dir.
target_compile_definitions(llama_controller_core PRIVATE
  LLAMA_CONTROLLER_SHARE_DIR="${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}")

# ROS wrapper: parameter loading and GaitCommand conversion.
add_library(llama_controller_ros src/ros/gait_ros.cpp)
target_include_directories(llama_controller_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(llama_controller_ros PUBLIC llama_controller_core ${catkin_LIBRARIES})
add_dependencies(llama_controller_ros ${catkin_EXPORTED_TARGETS})

# CLI: workspace and joint-speed demand of a gait.
add_executable(gait_check src/tools/gait_check.cpp)
target_link_libraries(gait_check llama_controller_core CLI11::CLI11 nlohmann_json::nlohmann_json)

install(TARGETS llama_controller_core llama_controller_ros gait_check
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/llama_controller/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(benchmark_FOUND)
  add_executable(bench_controller bench/bench_controller.cpp)
  target_link_libraries(bench_controller llama_controller_core benchmark::benchmark)
  install(TARGETS bench_controller RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING)
  # Core tests link only the core (+ urdfdom to read link inertias); they read
  # the installed URDF and gait file, so run them after install.
  catkin_add_gtest(test_llama_controller
    test/test_leg_kinematics.cpp test/test_toe_trajectory.cpp test/test_trot_schedule.cpp
    test/test_gait_params.cpp test/test_trot_controller.cpp test/test_leg_step.cpp test/test_twist_gait.cpp)
  target_link_libraries(test_llama_controller llama_controller_core ${urdfdom_LIBRARIES} gtest_main)
  target_include_directories(test_llama_controller SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
  # Own binary: it replaces the global operator new to count allocations.
  catkin_add_gtest(test_controller_no_alloc test/test_no_alloc.cpp)
  target_link_libraries(test_controller_no_alloc llama_controller_core gtest_main)
  # The ROS wrapper's conversions (no roscore needed).
  catkin_add_gtest(test_llama_controller_ros test/ros/test_gait_ros.cpp)
  target_link_libraries(test_llama_controller_ros llama_controller_ros gtest_main)
endif()
