# Habits in the tree (#12): every C/C++ file of the project's own folders formatted
# (scripts/format.sh --check) and no clang-tidy finding in firmware/, drivers/, hal/
# (scripts/tidy.sh, on this build folder's compile_commands.json). Label `habits`, not `unit`.
# Off until the tree has been formatted and the firmware/ findings fixed: configure with
# -DDC_HABITS=ON (or set the default below to ON) to make them part of the suite.
option(DC_HABITS "test formatting (clang-format) and clang-tidy findings, label habits" OFF)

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
  if(DC_CLANG_TIDY)
    # Two clang-tidy processes of its own: run alone so it does not oversubscribe the machine.
    add_test(NAME habits.tidy
             COMMAND ${CMAKE_COMMAND} -E env CLANG_TIDY=${DC_CLANG_TIDY}
                     ${PROJECT_SOURCE_DIR}/scripts/tidy.sh --build-dir ${CMAKE_BINARY_DIR} -j 2)
    set_tests_properties(habits.tidy PROPERTIES LABELS habits TIMEOUT 3600 RUN_SERIAL TRUE)
  else()
    dc_missing_tool_test(habits.tidy "clang-tidy not found (Debian package clang-tidy-14)" habits)
  endif()
endif()
