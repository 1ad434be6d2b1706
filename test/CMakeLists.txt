cmake_minimum_required(VERSION 3.16)
project(llama_system_tests)

find_package(catkin REQUIRED COMPONENTS roscpp tf2_ros llama_description)
llama_default_build_settings()
catkin_python_setup()
catkin_package()

# The main job's tools (scripts/main_job.sh): one navigation run through navigate.launch, the
# Tables III/IV + Figs. 8/9 report, the rviz figure bag; their code is the python package
# llama_system_tests (python/, setup.py).
catkin_install_python(PROGRAMS scripts/navigation_run.py scripts/results_report.py scripts/figure_bag.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # view_robot.launch headless: every foot frame reaches tf.
  add_rostest_gtest(test_view_robot launch/view_robot.test src/test_view_robot.cpp)
  target_include_directories(test_view_robot SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_view_robot ${catkin_LIBRARIES})
  # The results tools on hand-made result files and bags: tables, figures, figure bag, rviz export.
  add_rostest(launch/results_scripts.test)
  # The whole stack (navigate.launch) on both scenarios with both costs, the energy saving and the
  # retraining bag; a cancelled goal stops the robot; a killed simulator aborts the goal.
  add_rostest(launch/navigation.test)
  add_rostest(launch/goal_cancel.test)
  add_rostest(launch/goal_kill_sim.test)
endif()
