# `cmake --build build/host --target bench-sitl`: whole-run real-time factor and phase times of
# the SITL (a benchmark, so not a CTest entry: nothing here is asserted).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_custom_target(bench-sitl
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bench_sitl.py $<TARGET_FILE:dronecourse-sitl> --callgrind
  DEPENDS dronecourse-sitl USES_TERMINAL)
