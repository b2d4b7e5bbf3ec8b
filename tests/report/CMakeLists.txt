# The report pages in headless Chromium (playwright-core from node_modules, Debian's chromium):
# a SITL flight's page, a campaign's page, the checks tried on broken pages, and the flight
# unchanged by --report. Without node, chromium or node_modules the tests stand in as
# missing-tool tests (skipped on a developer's machine, failures under scripts/test.sh).
find_program(DC_NODE node)
find_program(DC_CHROMIUM chromium)
set(DC_REPORT_TOOLS_OK ON)
if(NOT DC_NODE OR NOT DC_CHROMIUM OR NOT EXISTS ${PROJECT_SOURCE_DIR}/node_modules/playwright-core/package.json
   OR NOT EXISTS ${PROJECT_SOURCE_DIR}/node_modules/three/build/three.core.js)
  set(DC_REPORT_TOOLS_OK OFF)
endif()

set(SITL $<TARGET_FILE:dronecourse-sitl>)
set(REPORT_TOOL $<TARGET_FILE:dronecourse-report>)
set(WORK ${CMAKE_CURRENT_BINARY_DIR})
set(FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/full_truck_2.jsonl ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/sonar_landing_3m.jsonl)

if(DC_REPORT_TOOLS_OK)
  # The whole mission (every phase, the platform and the truck) is about 2 s of SITL.
  add_test(NAME report.flight_page COMMAND ${DC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/flight_page_test.mjs
           ${WORK}/flight ${SITL} --mission full --seed 1)
  add_test(NAME report.campaign_page COMMAND ${DC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/campaign_page_test.mjs
           ${WORK}/campaign ${REPORT_TOOL} ${FIXTURES})
  add_test(NAME report.checks_catch_broken_pages COMMAND ${DC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/broken_page_test.mjs
           ${WORK}/broken ${SITL} ${REPORT_TOOL} ${FIXTURES})
  set_tests_properties(report.flight_page report.campaign_page report.checks_catch_broken_pages
                       PROPERTIES LABELS sim TIMEOUT 180)
else()
  dc_missing_tool_test(report_pages "node, chromium or node_modules (scripts/install-deps.sh) missing: report pages not tested" sim)
endif()
add_test(NAME report.same_flight COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/same_flight.sh ${WORK}/same ${SITL} --mission full --seed 2)
set_tests_properties(report.same_flight PROPERTIES LABELS sim TIMEOUT 120)
# dronecourse-report's command line: a usage error exits 2 and says what it takes.
add_test(NAME report.usage COMMAND ${PROJECT_SOURCE_DIR}/tests/sim/expect_exit.sh 2 "usage: dronecourse-report" -- ${REPORT_TOOL} nonsense)
add_test(NAME report.unreadable_log COMMAND ${PROJECT_SOURCE_DIR}/tests/sim/expect_exit.sh 2 "cannot read '/nonexistent.csv'" --
         ${REPORT_TOOL} flight /nonexistent.csv ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/full_truck_2.jsonl ${WORK}/x.html)
add_test(NAME report.sitl_unwritable_page COMMAND ${PROJECT_SOURCE_DIR}/tests/sim/expect_exit.sh 2 "--report: cannot write" --
         ${SITL} --mission hover --report /nonexistent/dir/x.html)
add_test(NAME report.sitl_batch_refused COMMAND ${PROJECT_SOURCE_DIR}/tests/sim/expect_exit.sh 2 "--batch cannot be combined" --
         ${SITL} --batch 2 --report x.html)
set_tests_properties(report.usage report.unreadable_log report.sitl_unwritable_page report.sitl_batch_refused PROPERTIES LABELS sim)
