# Gait experiments: calibration runs, the range-of-motion sweep and the gait
# optimiser (issue 4, docs/gait_calibration.md). Included from CMakeLists.txt
# once llama_bullet_sim_core exists.
find_package(Threads REQUIRED)
pkg_check_modules(NLOPT_CXX REQUIRED IMPORTED_TARGET nlopt_cxx)

target_sources(llama_bullet_sim_core PRIVATE src/gait_experiment.cpp)
target_link_libraries(llama_bullet_sim_core PUBLIC Threads::Threads)

add_executable(gait_eval src/tools/gait_eval.cpp)
target_link_libraries(gait_eval llama_bullet_sim_core CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(gait_sweep src/tools/gait_sweep.cpp)
target_link_libraries(gait_sweep llama_bullet_sim_core CLI11::CLI11 nlohmann_json::nlohmann_json)
# NLopt stays out of the core: only the optimiser executable links it.
add_executable(gait_optimize src/tools/gait_optimize.cpp)
target_link_libraries(gait_optimize llama_bullet_sim_core CLI11::CLI11 nlohmann_json::nlohmann_json
  PkgConfig::NLOPT_CXX)

install(TARGETS gait_eval gait_sweep gait_optimize RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# gait_sweep runs the plot script from its own directory.
catkin_install_python(PROGRAMS scripts/plot_gait_sweep.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_gait_experiment test/test_gait_experiment.cpp)
  target_link_libraries(test_gait_experiment llama_bullet_sim_core gtest_main)
  add_dependencies(test_gait_experiment gait_optimize gait_sweep)
  target_compile_definitions(test_gait_experiment PRIVATE
    GAIT_OPTIMIZE="$<TARGET_FILE:gait_optimize>"
    GAIT_SWEEP="$<TARGET_FILE:gait_sweep>"
    PLOT_GAIT_SWEEP="${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_gait_sweep.py")
endif()
