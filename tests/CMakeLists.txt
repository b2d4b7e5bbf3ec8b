# dc_missing_tool_test(NAME REASON LABEL): stands in for the tests a tool missing at configure
# time kept out of the suite, so the suite is never silently smaller: skipped (with the reason)
# on a developer's machine, a failure under CI=true or scripts/test.sh (tests/skip_or_fail.sh).
function(dc_missing_tool_test name reason label)
  add_test(NAME missing_tool.${name} COMMAND ${PROJECT_SOURCE_DIR}/tests/skip_or_fail.sh "${reason}")
  set_tests_properties(missing_tool.${name} PROPERTIES LABELS ${label} SKIP_RETURN_CODE 77)
endfunction()

dc_add_subdirectories()
