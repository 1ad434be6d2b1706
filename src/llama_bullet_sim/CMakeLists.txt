cmake_minimum_required(VERSION 3.16)
project(llama_bullet_sim)

find_package(catkin REQUIRED COMPONENTS roscpp llama_description llama_controller llama_msgs)
find_package(Eigen3 REQUIRED)
llama_default_build_settings()

catkin_package(INCLUDE_DIRS include CATKIN_DEPENDS roscpp llama_description llama_controller llama_msgs)

# ROS-free core (filled by its issue); header-only for now.
add_library(llama_bullet_sim_core INTERFACE)
target_include_directories(llama_bullet_sim_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> ${EIGEN3_INCLUDE_DIRS})

# ROS wrapper.
add_library(llama_bullet_sim_ros INTERFACE)
target_include_directories(llama_bullet_sim_ros INTERFACE ${catkin_INCLUDE_DIRS})
target_link_libraries(llama_bullet_sim_ros INTERFACE llama_bullet_sim_core ${catkin_LIBRARIES})

install(DIRECTORY include/llama_bullet_sim/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
