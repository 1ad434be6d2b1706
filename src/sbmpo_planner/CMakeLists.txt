cmake_minimum_required(VERSION 3.16)
project(sbmpo_planner)

find_package(catkin REQUIRED COMPONENTS roscpp llama_msgs stride_model)
find_package(Eigen3 REQUIRED)
llama_default_build_settings()

catkin_package(INCLUDE_DIRS include CATKIN_DEPENDS roscpp llama_msgs stride_model)

# ROS-free core (filled by its issue); header-only for now.
add_library(sbmpo_planner_core INTERFACE)
target_include_directories(sbmpo_planner_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> ${EIGEN3_INCLUDE_DIRS})

# ROS wrapper.
add_library(sbmpo_planner_ros INTERFACE)
target_include_directories(sbmpo_planner_ros INTERFACE ${catkin_INCLUDE_DIRS})
target_link_libraries(sbmpo_planner_ros INTERFACE sbmpo_planner_core ${catkin_LIBRARIES})

install(DIRECTORY include/sbmpo_planner/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
