cmake_minimum_required(VERSION 3.16)
project(llama_bullet_sim)

set(ROS_COMPONENTS roscpp llama_description llama_world llama_controller llama_msgs std_msgs sensor_msgs
  geometry_msgs nav_msgs visualization_msgs rosgraph_msgs tf2_ros)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(benchmark QUIET)
find_package(PkgConfig REQUIRED)
# Double-precision Bullet: K = 1e6 N/m penetrations are ~1e-4 m.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
llama_default_build_settings()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES llama_bullet_sim_core llama_bullet_sim_ros
  CATKIN_DEPENDS ${ROS_COMPONENTS}
)

# ROS-free core.
llama_core_libraries(CORE_DEPS llama_description llama_world llama_controller)
add_library(llama_bullet_sim_core
  src/motor_model.cpp
  src/ground_contact.cpp
  src/physics_world.cpp
  src/stride_tracker.cpp
  src/simulator.cpp
  src/controller_factory.cpp
  src/start_stop_controller.cpp
  src/plan_follower.cpp
  src/run.cpp)
target_include_directories(llama_bullet_sim_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> ${EIGEN3_INCLUDE_DIRS})
target_include_directories(llama_bullet_sim_core SYSTEM PUBLIC
  ${llama_description_INCLUDE_DIRS} ${llama_world_INCLUDE_DIRS} ${llama_controller_INCLUDE_DIRS})
target_include_directories(llama_bullet_sim_core SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(llama_bullet_sim_core PUBLIC ${CORE_DEPS} yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::BULLET ${urdfdom_LIBRARIES})

# ROS wrapper: message conversions and the sim node.
add_library(llama_bullet_sim_ros src/ros/conversions.cpp src/ros/llama_sim_ros.cpp)
target_include_directories(llama_bullet_sim_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(llama_bullet_sim_ros PUBLIC llama_bullet_sim_core ${catkin_LIBRARIES})
add_dependencies(llama_bullet_sim_ros ${catkin_EXPORTED_TARGETS})

add_executable(llama_sim_node src/ros/llama_sim_node.cpp)
target_link_libraries(llama_sim_node llama_bullet_sim_ros)
set(SIM_EXECUTABLES llama_sim_node)

# Physics steps per second of the standing robot (docs/simulator.md).
if(benchmark_FOUND)
  add_executable(bench_sim benchmark/bench_sim.cpp)
  target_link_libraries(bench_sim llama_bullet_sim_core benchmark::benchmark)
  list(APPEND SIM_EXECUTABLES bench_sim)
endif()

install(TARGETS llama_bullet_sim_core llama_bullet_sim_ros ${SIM_EXECUTABLES}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/llama_bullet_sim/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Core tests link only the core (plus urdfdom for an independent kinematics check).
  catkin_add_gtest(test_llama_bullet_sim
    test/test_motor_model.cpp
    test/test_ground_contact.cpp
    test/test_physics_world.cpp
    test/test_simulator.cpp
    test/test_run.cpp)
  target_link_libraries(test_llama_bullet_sim llama_bullet_sim_core ${urdfdom_LIBRARIES} gtest_main)
  target_include_directories(test_llama_bullet_sim SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_compile_definitions(test_llama_bullet_sim PRIVATE
    LLAMA_BULLET_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  # Start/stop trot, plan files, open-loop plan runs (docs/navigation.md).
  catkin_add_gtest(test_plan_follower test/test_plan_follower.cpp)
  target_link_libraries(test_plan_follower llama_bullet_sim_core gtest_main)

  # Node test: starts llama_sim_node, checks its topics, stops it with SIGINT.
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_sim_node test/ros/sim_node.test test/ros/test_sim_node.cpp)
  target_link_libraries(test_sim_node ${catkin_LIBRARIES} gtest)
  target_include_directories(test_sim_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  add_dependencies(test_sim_node llama_sim_node ${catkin_EXPORTED_TARGETS})
  target_compile_definitions(test_sim_node PRIVATE
    LLAMA_SIM_NODE="$<TARGET_FILE:llama_sim_node>"
    LLAMA_BULLET_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
endif()
