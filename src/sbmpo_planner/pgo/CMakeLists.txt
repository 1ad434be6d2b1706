# The profiling half of SBMPO_PGO (see ../CMakeLists.txt): the core library's sources built with
# instrumentation into a static library of their own, and the training program linked with it.
# Each object's profile (.gcda) is written next to it when the program runs. Defined in a directory
# of its own so that the sources here do not carry the OBJECT_DEPENDS on the profile that the
# optimised library's sources carry there.
list(TRANSFORM CORE_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE PGO_SOURCES)
add_library(sbmpo_planner_core_instr STATIC ${PGO_SOURCES})
sbmpo_core_settings(sbmpo_planner_core_instr)
# Compiled like the shared library (position-independent code inlines differently).
set_target_properties(sbmpo_planner_core_instr PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(sbmpo_planner_core_instr PRIVATE -fprofile-generate -fprofile-update=single)
add_executable(sbmpo_pgo_train ${PROJECT_SOURCE_DIR}/bench/pgo_train.cpp)
target_link_libraries(sbmpo_pgo_train sbmpo_planner_core_instr)
target_link_options(sbmpo_pgo_train PRIVATE -fprofile-generate)
