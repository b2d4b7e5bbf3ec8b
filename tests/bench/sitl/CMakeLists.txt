# `cmake --build build/host --target bench-sitl`: whole-run real-time factor and phase times of
# the SITL against the bare physics of the same world, and a callgrind breakdown of where the
# SITL's instructions go (a benchmark, so not a CTest entry: nothing here is asserted).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(PkgConfig REQUIRED)
# The yardstick: the mission's world in ODE alone (no firmware, no CAN, no sensor models), kept by
# the workplace beside the tree (../shared/bench); built when it is there.
set(DC_ODE_BASELINE_SOURCE "${PROJECT_SOURCE_DIR}/../shared/bench/ode_baseline.cpp"
    CACHE FILEPATH "bare-ODE reference world for bench-sitl")
set(baseline_args "")
if(EXISTS "${DC_ODE_BASELINE_SOURCE}")
  add_executable(ode_baseline EXCLUDE_FROM_ALL "${DC_ODE_BASELINE_SOURCE}")
  pkg_check_modules(ODE_BASELINE REQUIRED IMPORTED_TARGET ode)
  target_link_libraries(ode_baseline PRIVATE PkgConfig::ODE_BASELINE)
  # Not the project's code: its style is not held to the project's warnings.
  target_compile_options(ode_baseline PRIVATE -w)
  set(baseline_args --baseline $<TARGET_FILE:ode_baseline>)
endif()
add_custom_target(bench-sitl
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bench_sitl.py $<TARGET_FILE:dronecourse-sitl> ${baseline_args} --callgrind --cache-sim
  DEPENDS dronecourse-sitl USES_TERMINAL)
if(TARGET ode_baseline)
  add_dependencies(bench-sitl ode_baseline)
endif()
