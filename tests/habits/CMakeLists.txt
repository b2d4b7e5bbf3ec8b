# Habits in the tree (#12): every C/C++ file of the project's own folders formatted
# (scripts/format.sh --check) and no clang-tidy finding in firmware/, drivers/, hal/
# (scripts/tidy.sh, on this build folder's compile_commands.json). Label `habits`, not `unit`.
# The tree is formatted, so the format check is part of the suite. clang-tidy still has 14
# findings in firmware/ (listed in the README) and takes ~10 min: it joins the suite with
# -DDC_TIDY=ON once they are fixed.
option(DC_HABITS "test formatting (clang-format), label habits" ON)
option(DC_TIDY "test clang-tidy findings too (label habits)" OFF)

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
  if(NOT DC_TIDY)
    # not part of the suite yet (see above)
  elseif(DC_CLANG_TIDY)
    # Two clang-tidy processes of its own: run alone so it does not oversubscribe the machine.
    add_test(NAME habits.tidy
             COMMAND ${CMAKE_COMMAND} -E env CLANG_TIDY=${DC_CLANG_TIDY}
                     ${PROJECT_SOURCE_DIR}/scripts/tidy.sh --build-dir ${CMAKE_BINARY_DIR} -j 2)
    set_tests_properties(habits.tidy PROPERTIES LABELS habits TIMEOUT 3600 RUN_SERIAL TRUE)
  else()
    dc_missing_tool_test(habits.tidy "clang-tidy not found (Debian package clang-tidy-14)" habits)
  endif()
endif()
