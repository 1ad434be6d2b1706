cmake_minimum_required(VERSION 3.16)
project(llama_description)

include(cmake/llama_description-extras.cmake)
llama_default_build_settings()

find_package(catkin REQUIRED COMPONENTS roscpp sensor_msgs)
find_package(Eigen3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES llama_description_core llama_description_ros
  CATKIN_DEPENDS roscpp sensor_msgs
  DEPENDS EIGEN3 urdfdom
  CFG_EXTRAS llama_description-extras.cmake
)

# ROS-free core: parameter structs, the YAML field reader and the URDF reader.
add_library(llama_description_core src/params.cpp src/robot_description.cpp src/yaml_reader.cpp src/files.cpp)
target_include_directories(llama_description_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> ${EIGEN3_INCLUDE_DIRS})
target_link_libraries(llama_description_core PUBLIC ${urdfdom_LIBRARIES} yaml-cpp)
target_include_directories(llama_description_core SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
# Data files resolve from the install share dir; a devel-space build uses the sources.
target_compile_definitions(llama_description_core PRIVATE
  LLAMA_DESCRIPTION_SHARE_DIR="${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}")

add_library(llama_description_ros src/ros/params_ros.cpp)
target_include_directories(llama_description_ros PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(llama_description_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(llama_description_ros PUBLIC llama_description_core ${catkin_LIBRARIES})

add_executable(nominal_joint_state_publisher src/ros/nominal_joint_state_publisher_node.cpp)
target_link_libraries(nominal_joint_state_publisher llama_description_ros)

install(TARGETS llama_description_core llama_description_ros nominal_joint_state_publisher
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/llama_description/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch rviz urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS scripts/generate_urdf.py scripts/rviz_export.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Core tests link only the core library. They read the installed data files,
  # so run after install (colcon builds and installs before it tests).
  catkin_add_gtest(test_llama_description test/test_urdf.cpp test/test_params.cpp test/test_yaml_reader.cpp
    test/test_files.cpp)
  target_link_libraries(test_llama_description llama_description_core gtest_main)
  target_compile_definitions(test_llama_description PRIVATE
    LLAMA_DESCRIPTION_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()
