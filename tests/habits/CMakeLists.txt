# Habits in the tree (#12): every C/C++ file of the project's own folders formatted
# (scripts/format.sh --check) and no clang-tidy finding in firmware/, drivers/, hal/
# (scripts/tidy.sh, on this build folder's compile_commands.json). Label `habits`, not `unit`.
# Both are part of the suite: the tree is formatted and has no clang-tidy finding. clang-tidy
# costs about a CPU-minute (107 sources, Eigen-heavy, checked in units); -DDC_TIDY=OFF leaves it out of a quick
# local run.
option(DC_HABITS "test formatting (clang-format), label habits" ON)
option(DC_TIDY "test clang-tidy findings too (label habits)" ON)

if(DC_HABITS)
  find_program(DC_CLANG_FORMAT NAMES clang-format-14 clang-format)
  find_program(DC_CLANG_TIDY NAMES clang-tidy-14 clang-tidy)
  if(DC_CLANG_FORMAT)
    add_test(NAME habits.format
             COMMAND ${CMAKE_COMMAND} -E env CLANG_FORMAT=${DC_CLANG_FORMAT}
                     ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
    set_tests_properties(habits.format PROPERTIES LABELS habits TIMEOUT 300)
  else()
    dc_missing_tool_test(habits.format "clang-format not found (Debian package clang-format-14)" habits)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME habits.tidy_units COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tidy_units_test.py)
  set_tests_properties(habits.tidy_units PROPERTIES LABELS habits TIMEOUT 60)
  if(NOT DC_TIDY)
    # left out on request (see above)
  elseif(DC_CLANG_TIDY)
    # One clang-tidy process: it takes one of CTest's slots while the other tests run beside it
    # (the suite's wall time grows by about half its CPU time; tidy.sh checks the tree in units).
    add_test(NAME habits.tidy
             COMMAND ${CMAKE_COMMAND} -E env CLANG_TIDY=${DC_CLANG_TIDY}
                     ${PROJECT_SOURCE_DIR}/scripts/tidy.sh --build-dir ${CMAKE_BINARY_DIR} -j 1)
    set_tests_properties(habits.tidy PROPERTIES LABELS habits TIMEOUT 3600 COST 1000)
  else()
    dc_missing_tool_test(habits.tidy "clang-tidy not found (Debian package clang-tidy-14)" habits)
  endif()
endif()
