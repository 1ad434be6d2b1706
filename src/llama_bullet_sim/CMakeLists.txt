cmake_minimum_required(VERSION 3.16)
project(llama_bullet_sim)

find_package(catkin REQUIRED COMPONENTS roscpp llama_description llama_controller llama_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
# Double-precision Bullet: K = 1e6 N/m penetrations are ~1e-4 m.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
llama_default_build_settings()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES llama_bullet_sim_core
  CATKIN_DEPENDS roscpp llama_description llama_controller llama_msgs
)

# ROS-free core.
llama_core_libraries(CORE_DEPS llama_description llama_controller)
add_library(llama_bullet_sim_core
  src/scenario.cpp
  src/motor_model.cpp
  src/ground_contact.cpp
  src/physics_world.cpp
  src/stride_tracker.cpp
  src/simulator.cpp)
target_include_directories(llama_bullet_sim_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> ${EIGEN3_INCLUDE_DIRS})
target_include_directories(llama_bullet_sim_core SYSTEM PUBLIC
  ${llama_description_INCLUDE_DIRS} ${llama_controller_INCLUDE_DIRS})
target_include_directories(llama_bullet_sim_core SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(llama_bullet_sim_core PUBLIC ${CORE_DEPS} yaml-cpp
  PRIVATE PkgConfig::BULLET ${urdfdom_LIBRARIES})

install(TARGETS llama_bullet_sim_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/llama_bullet_sim/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Core tests link only the core (plus urdfdom for an independent kinematics check).
  catkin_add_gtest(test_llama_bullet_sim
    test/test_scenario.cpp
    test/test_motor_model.cpp
    test/test_ground_contact.cpp
    test/test_physics_world.cpp
    test/test_simulator.cpp)
  target_link_libraries(test_llama_bullet_sim llama_bullet_sim_core ${urdfdom_LIBRARIES} gtest_main)
  target_include_directories(test_llama_bullet_sim SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_compile_definitions(test_llama_bullet_sim PRIVATE
    LLAMA_BULLET_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
endif()
