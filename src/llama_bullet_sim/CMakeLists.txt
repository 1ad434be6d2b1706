cmake_minimum_required(VERSION 3.16)
project(llama_bullet_sim)

find_package(catkin REQUIRED COMPONENTS roscpp llama_description llama_controller llama_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
llama_default_build_settings()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES llama_bullet_sim_core
  CATKIN_DEPENDS roscpp llama_description llama_controller llama_msgs
)

# ROS-free core.
llama_core_libraries(CORE_DEPS llama_description llama_controller)
add_library(llama_bullet_sim_core src/scenario.cpp)
target_include_directories(llama_bullet_sim_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> ${EIGEN3_INCLUDE_DIRS})
target_include_directories(llama_bullet_sim_core SYSTEM PUBLIC
  ${llama_description_INCLUDE_DIRS} ${llama_controller_INCLUDE_DIRS})
target_link_libraries(llama_bullet_sim_core PUBLIC ${CORE_DEPS} yaml-cpp)

install(TARGETS llama_bullet_sim_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/llama_bullet_sim/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_scenario test/test_scenario.cpp)
  target_link_libraries(test_scenario llama_bullet_sim_core gtest_main)
  target_compile_definitions(test_scenario PRIVATE
    LLAMA_BULLET_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
endif()
