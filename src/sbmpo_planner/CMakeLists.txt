cmake_minimum_required(VERSION 3.16)
project(sbmpo_planner)

find_package(catkin REQUIRED COMPONENTS roscpp llama_description llama_world llama_msgs stride_model
  geometry_msgs nav_msgs visualization_msgs pluginlib tf2_ros tf2_geometry_msgs actionlib move_base_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
llama_default_build_settings()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES sbmpo_planner_core sbmpo_planner_ros sbmpc_tracker_ros
  CATKIN_DEPENDS roscpp llama_description llama_world llama_msgs stride_model geometry_msgs nav_msgs
    visualization_msgs pluginlib tf2_ros tf2_geometry_msgs actionlib move_base_msgs
)

set(SHARE_DIR "${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}")

# ROS-free core: SBMPO, LPA*, samplers, costs, collision checking, plan I/O.
llama_core_libraries(CORE_DEPS llama_world llama_description stride_model)
set(CORE_SOURCES
  src/model.cpp src/options.cpp src/sampler.cpp src/collision.cpp src/cost.cpp src/params.cpp src/planner.cpp src/primitives.cpp
  src/planner_heuristic.cpp src/request_checks.cpp src/plan_extraction.cpp src/planner_invariants.cpp src/planner_sampler.cpp
  src/heuristic.cpp src/distance_field.cpp src/plan_io.cpp src/stride_model_adapter.cpp src/sbmpc_tracker.cpp
  src/goal_result.cpp src/goal_recorder.cpp)
# What the core library and the profiling copy of it (pgo/) are built with.
macro(sbmpo_core_settings target)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> ${EIGEN3_INCLUDE_DIRS})
  target_include_directories(${target} SYSTEM PUBLIC
    ${llama_world_INCLUDE_DIRS} ${llama_description_INCLUDE_DIRS} ${stride_model_INCLUDE_DIRS})
  target_link_libraries(${target} PUBLIC ${CORE_DEPS} yaml-cpp nlohmann_json::nlohmann_json)
  target_compile_definitions(${target} PRIVATE SBMPO_PLANNER_SHARE_DIR="${SHARE_DIR}")
endmacro()
add_library(sbmpo_planner_core ${CORE_SOURCES})
sbmpo_core_settings(sbmpo_planner_core)

# Profile-guided build of the core library (GCC, optimised builds; docs/planner.md "A
# profile-guided build"): an instrumented copy plans on generated problems (bench/pgo_train.cpp),
# and the library is compiled with that profile. -DSBMPO_PGO=OFF builds it without.
option(SBMPO_PGO "Build sbmpo_planner_core with a profile of generated planning problems" ON)
string(TOUPPER "${CMAKE_BUILD_TYPE}" SBMPO_BUILD_TYPE)
if(SBMPO_PGO AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND SBMPO_BUILD_TYPE MATCHES "^(RELEASE|RELWITHDEBINFO)$")
  add_subdirectory(pgo)
  set(SBMPO_PGO_STAMP ${CMAKE_CURRENT_BINARY_DIR}/pgo_profile.stamp)
  set(SBMPO_PGO_OBJECTS ${CMAKE_CURRENT_BINARY_DIR}/pgo/CMakeFiles/sbmpo_planner_core_instr.dir)
  add_custom_command(OUTPUT ${SBMPO_PGO_STAMP}
    COMMAND ${CMAKE_COMMAND} -DDIR=${SBMPO_PGO_OBJECTS} -DACTION=clear -P ${CMAKE_CURRENT_SOURCE_DIR}/pgo/profile.cmake
    COMMAND sbmpo_pgo_train ${CMAKE_CURRENT_SOURCE_DIR}/config/sbmpo.yaml ${CMAKE_CURRENT_SOURCE_DIR}/config/sbmpo_fast.yaml
    COMMAND ${CMAKE_COMMAND} -DDIR=${SBMPO_PGO_OBJECTS} -DACTION=copy
      -DTO=${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/sbmpo_planner_core.dir/src -P ${CMAKE_CURRENT_SOURCE_DIR}/pgo/profile.cmake
    COMMAND ${CMAKE_COMMAND} -E touch ${SBMPO_PGO_STAMP}
    DEPENDS sbmpo_pgo_train ${CMAKE_CURRENT_SOURCE_DIR}/config/sbmpo.yaml ${CMAKE_CURRENT_SOURCE_DIR}/config/sbmpo_fast.yaml
    COMMENT "Profiling sbmpo_planner_core on generated problems (SBMPO_PGO)")
  set_source_files_properties(${CORE_SOURCES} PROPERTIES OBJECT_DEPENDS ${SBMPO_PGO_STAMP})
  # -w: with -fprofile-partial-training GCC prints "Missing counts for called function ..." (no
  # option turns it off) for functions it inlines differently than the instrumented build did;
  # the sources' own warnings still show, in the instrumented build of the same files (pgo/).
  target_compile_options(sbmpo_planner_core PRIVATE -fprofile-use -fprofile-partial-training -w)
  message(STATUS "sbmpo_planner_core: profile-guided build (SBMPO_PGO)")
endif()

# Headless command-line tool (no ROS).
add_executable(sbmpo_plan src/tools/sbmpo_plan.cpp)
target_link_libraries(sbmpo_plan sbmpo_planner_core CLI11::CLI11)

# ROS wrapper: message conversions, the BaseGlobalPlanner implementation, the node.
add_library(sbmpo_planner_ros src/ros/params_ros.cpp src/ros/conversions.cpp src/ros/sbmpo_global_planner.cpp
  src/ros/planner_ros.cpp)
target_include_directories(sbmpo_planner_ros PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(sbmpo_planner_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(sbmpo_planner_ros PUBLIC sbmpo_planner_core ${catkin_LIBRARIES})
add_dependencies(sbmpo_planner_ros ${catkin_EXPORTED_TARGETS})

# The pluginlib plugin (sbmpo_planner_plugins.xml).
add_library(sbmpo_planner_plugin src/ros/plugin_export.cpp)
target_link_libraries(sbmpo_planner_plugin sbmpo_planner_ros)

add_executable(sbmpo_planner_node src/ros/sbmpo_planner_node.cpp)
target_link_libraries(sbmpo_planner_node sbmpo_planner_ros)

# The SBMPC tracker node: move_base action server, one GaitCommand per stride.
add_library(sbmpc_tracker_ros src/ros/sbmpc_tracker_ros.cpp)
target_link_libraries(sbmpc_tracker_ros PUBLIC sbmpo_planner_ros)
add_executable(sbmpc_tracker_node src/ros/sbmpc_tracker_node.cpp)
target_link_libraries(sbmpc_tracker_node sbmpc_tracker_ros)

# Benchmarks (not part of the test run): Google Benchmark timings.
find_package(benchmark REQUIRED)
add_executable(bench_planner bench/bench_planner.cpp)
target_link_libraries(bench_planner sbmpo_planner_core benchmark::benchmark)
add_executable(bench_tracker bench/bench_tracker.cpp)
target_link_libraries(bench_tracker sbmpo_planner_core benchmark::benchmark)

install(TARGETS sbmpo_planner_core sbmpo_plan sbmpo_planner_ros sbmpo_planner_plugin sbmpo_planner_node
  bench_planner bench_tracker sbmpc_tracker_ros sbmpc_tracker_node
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/sbmpo_planner/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch maps scenarios DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS scripts/benchmark_set.py scripts/planner_quality.py scripts/planner_targets.py scripts/random_starts.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES sbmpo_planner_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_sbmpo_core
    test/test_sampler.cpp test/test_model.cpp test/test_collision.cpp test/test_planner.cpp test/test_goal_recorder.cpp
    test/test_distance_field.cpp test/test_turn_bound.cpp)
  target_link_libraries(test_sbmpo_core sbmpo_planner_core gtest_main)
  # Scenarios with the installed stride model, plan files and the command-line tool.
  catkin_add_gtest(test_sbmpo_scenarios test/test_scenarios.cpp)
  target_link_libraries(test_sbmpo_scenarios sbmpo_planner_core gtest_main)
  target_compile_definitions(test_sbmpo_scenarios PRIVATE SBMPO_PLAN_EXE="$<TARGET_FILE:sbmpo_plan>"
    SBMPO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  add_dependencies(test_sbmpo_scenarios sbmpo_plan)
  # SBMPC tracker on stride-level plants (perfect and biased models, a blocked plan).
  catkin_add_gtest(test_sbmpc_tracker test/test_sbmpc_tracker.cpp)
  target_link_libraries(test_sbmpc_tracker sbmpo_planner_core gtest_main)

  # Node and plugin tests (rostest).
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_planner_node test/ros/planner_node.test test/ros/test_planner_node.cpp)
  target_link_libraries(test_planner_node sbmpo_planner_ros)
  add_dependencies(test_planner_node sbmpo_planner_node)
  add_rostest_gtest(test_plugin test/ros/plugin.test test/ros/test_plugin.cpp)
  target_link_libraries(test_plugin sbmpo_planner_ros)
  add_dependencies(test_plugin sbmpo_planner_plugin)
  # planner_targets.py on saved bench_planner runs and one short real run.
  add_rostest(test/ros/planner_targets.test DEPENDENCIES bench_planner)
  # benchmark_set.py's problems: the same on every run, each a valid scenario.
  add_rostest(test/ros/benchmark_set.test DEPENDENCIES sbmpo_plan)
endif()
