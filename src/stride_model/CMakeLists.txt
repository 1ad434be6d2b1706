cmake_minimum_required(VERSION 3.16)
project(stride_model)

find_package(catkin REQUIRED COMPONENTS roscpp llama_msgs llama_bullet_sim)
find_package(Eigen3 REQUIRED)
llama_default_build_settings()

catkin_package(INCLUDE_DIRS include CATKIN_DEPENDS roscpp llama_msgs llama_bullet_sim)

# ROS-free core (filled by its issue); header-only for now.
add_library(stride_model_core INTERFACE)
target_include_directories(stride_model_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> ${EIGEN3_INCLUDE_DIRS})

# ROS wrapper.
add_library(stride_model_ros INTERFACE)
target_include_directories(stride_model_ros INTERFACE ${catkin_INCLUDE_DIRS})
target_link_libraries(stride_model_ros INTERFACE stride_model_core ${catkin_LIBRARIES})

install(DIRECTORY include/stride_model/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
