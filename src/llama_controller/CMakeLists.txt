cmake_minimum_required(VERSION 3.16)
project(llama_controller)

find_package(catkin REQUIRED COMPONENTS roscpp llama_description llama_msgs)
find_package(Eigen3 REQUIRED)
llama_default_build_settings()

catkin_package(INCLUDE_DIRS include CATKIN_DEPENDS roscpp llama_description llama_msgs)

# ROS-free core (filled by its issue); header-only for now.
add_library(llama_controller_core INTERFACE)
llama_core_libraries(CORE_DEPS llama_description)
target_link_libraries(llama_controller_core INTERFACE ${CORE_DEPS})
target_include_directories(llama_controller_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> ${EIGEN3_INCLUDE_DIRS} ${llama_description_INCLUDE_DIRS})

# ROS wrapper.
add_library(llama_controller_ros INTERFACE)
target_include_directories(llama_controller_ros INTERFACE ${catkin_INCLUDE_DIRS})
target_link_libraries(llama_controller_ros INTERFACE llama_controller_core ${catkin_LIBRARIES})

install(DIRECTORY include/llama_controller/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
