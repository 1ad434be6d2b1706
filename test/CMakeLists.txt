cmake_minimum_required(VERSION 3.16)
project(llama_system_tests)

find_package(catkin REQUIRED COMPONENTS roscpp tf2_ros llama_description)
llama_default_build_settings()
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # view_robot.launch headless: every foot frame reaches tf.
  add_rostest_gtest(test_view_robot launch/view_robot.test src/test_view_robot.cpp)
  target_include_directories(test_view_robot SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_view_robot ${catkin_LIBRARIES})
endif()
