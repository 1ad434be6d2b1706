cmake_minimum_required(VERSION 3.16)
project(stride_model)

find_package(catkin REQUIRED COMPONENTS roscpp rosbag_storage std_msgs std_srvs llama_msgs llama_description
  llama_world)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(benchmark QUIET)
find_package(Threads REQUIRED)
llama_default_build_settings()
llama_core_libraries(CORE_DEPS llama_description llama_world)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES stride_model_core stride_model_ros
  CATKIN_DEPENDS roscpp rosbag_storage std_msgs std_srvs llama_msgs llama_description llama_world
  DEPENDS EIGEN3
)

set(SHARE_DIR "${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}")
set(BIN_DIR "${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}")

# ROS-free core: MLP, LM trainer, model file, run plan, collection machinery, the provisional
# synthetic stride source (the simulator's source is llama_experiments').
add_library(stride_model_core
  src/collector.cpp
  src/mlp_kernel_baseline.cpp
  src/mlp_kernel_select.cpp
  src/random.cpp
  src/run_plan.cpp
  src/statistics.cpp
  src/stride_model.cpp
  src/stride_sample.cpp
  src/synthetic_source.cpp
  src/training.cpp
  src/yaml_params.cpp)
target_include_directories(stride_model_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> ${llama_description_INCLUDE_DIRS}
  ${llama_world_INCLUDE_DIRS})
target_include_directories(stride_model_core SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS})
target_link_libraries(stride_model_core PUBLIC ${CORE_DEPS} nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp Threads::Threads)
# detail::sigmoid's clamps vectorise only when comparisons may be assumed not to trap (the stack
# never enables FP exceptions); this changes no result.
target_compile_options(stride_model_core PRIVATE -fno-trapping-math)
# The prediction kernel is built again for AVX2+FMA and for AVX-512 and chosen at run time from
# CPUID; those translation units hold no Eigen and nothing with external inline linkage.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_sources(stride_model_core PRIVATE src/mlp_kernel_avx2.cpp src/mlp_kernel_avx512.cpp)
  set_source_files_properties(src/mlp_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(src/mlp_kernel_avx512.cpp PROPERTIES COMPILE_OPTIONS
    "-mavx512f;-mavx512dq;-mavx512vl;-mavx512bw;-mavx2;-mfma;-mprefer-vector-width=512")
  set_source_files_properties(src/mlp_kernel_select.cpp PROPERTIES COMPILE_DEFINITIONS STRIDE_MODEL_HAVE_X86_KERNELS)
endif()
# Data files resolve from the install share dir (tests run after colcon installs).
target_compile_definitions(stride_model_core PRIVATE STRIDE_MODEL_SHARE_DIR="${SHARE_DIR}")

# ROS wrapper: rosbag I/O of llama_msgs/StrideReport and the model node.
add_library(stride_model_ros src/ros/stride_bag.cpp src/ros/stride_model_ros.cpp)
target_include_directories(stride_model_ros PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(stride_model_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(stride_model_ros PUBLIC stride_model_core ${catkin_LIBRARIES})
add_dependencies(stride_model_ros ${catkin_EXPORTED_TARGETS})

add_executable(stride_model_node src/ros/stride_model_node.cpp)
target_link_libraries(stride_model_node stride_model_ros)

# Command-line tools: rosrun stride_model train|predict.
foreach(tool train predict)
  add_executable(stride_model_${tool} src/tools/${tool}_main.cpp)
  set_target_properties(stride_model_${tool} PROPERTIES OUTPUT_NAME ${tool})
  target_link_libraries(stride_model_${tool} stride_model_ros CLI11::CLI11)
  target_compile_definitions(stride_model_${tool} PRIVATE STRIDE_MODEL_SHARE_DIR="${SHARE_DIR}"
    STRIDE_MODEL_PLOT_SCRIPT="${BIN_DIR}/plot_stride_model.py")
endforeach()
# predict needs no ROS library.
target_link_libraries(stride_model_predict stride_model_core)

set(INSTALL_TARGETS stride_model_core stride_model_ros stride_model_node
  stride_model_train stride_model_predict)
if(benchmark_FOUND)
  add_executable(bench_stride_model bench/bench_stride_model.cpp)
  target_link_libraries(bench_stride_model stride_model_core benchmark::benchmark)
  target_compile_definitions(bench_stride_model PRIVATE STRIDE_MODEL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  list(APPEND INSTALL_TARGETS bench_stride_model)
endif()

install(TARGETS ${INSTALL_TARGETS}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/stride_model/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS scripts/plot_stride_model.py scripts/fit_transients.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Core tests link only the core library.
  catkin_add_gtest(test_stride_model_core
    test/test_mlp.cpp test/test_lm_trainer.cpp test/test_statistics.cpp test/test_model_file.cpp
    test/test_run_plan.cpp)
  target_link_libraries(test_stride_model_core stride_model_core gtest_main)
  target_compile_definitions(test_stride_model_core PRIVATE STRIDE_MODEL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  # rosbag I/O and the tools; no roscore needed.
  catkin_add_gtest(test_stride_bag test/test_stride_bag.cpp test/test_tools.cpp)
  target_link_libraries(test_stride_bag stride_model_ros gtest_main)
  target_compile_definitions(test_stride_bag PRIVATE STRIDE_MODEL_BIN_DIR="${BIN_DIR}"
    STRIDE_MODEL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  find_package(rostest REQUIRED)
  add_rostest_gtest(test_stride_model_node test/ros/stride_model_node.test test/ros/test_stride_model_node.cpp)
  target_link_libraries(test_stride_model_node stride_model_ros)
endif()
