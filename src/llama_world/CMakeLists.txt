cmake_minimum_required(VERSION 3.16)
project(llama_world)

find_package(catkin REQUIRED COMPONENTS llama_description llama_msgs roscpp geometry_msgs nav_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
llama_default_build_settings()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES llama_world_core llama_world_ros
  CATKIN_DEPENDS llama_description llama_msgs roscpp geometry_msgs nav_msgs
  DEPENDS EIGEN3
)

# ROS-free core: scenario and map files, rasterisation, plan files. Links no simulator, no planner.
llama_core_libraries(CORE_DEPS llama_description)
add_library(llama_world_core src/gait_command.cpp src/scenario.cpp src/plan_file.cpp)
target_include_directories(llama_world_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> ${EIGEN3_INCLUDE_DIRS})
target_include_directories(llama_world_core SYSTEM PUBLIC ${llama_description_INCLUDE_DIRS})
target_link_libraries(llama_world_core PUBLIC ${CORE_DEPS} yaml-cpp nlohmann_json::nlohmann_json)

# ROS wrapper: the one conversion of each world type to and from its message.
add_library(llama_world_ros src/ros/conversions.cpp)
target_include_directories(llama_world_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(llama_world_ros PUBLIC llama_world_core ${catkin_LIBRARIES})
add_dependencies(llama_world_ros ${catkin_EXPORTED_TARGETS})

install(TARGETS llama_world_core llama_world_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/llama_world/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_llama_world test/test_scenario.cpp test/test_plan_file.cpp)
  target_link_libraries(test_llama_world llama_world_core gtest_main)
  target_compile_definitions(test_llama_world PRIVATE LLAMA_WORLD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  catkin_add_gtest(test_llama_world_ros test/ros/test_conversions.cpp)
  target_link_libraries(test_llama_world_ros llama_world_ros gtest_main)
endif()
