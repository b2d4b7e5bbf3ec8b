# The ULog logger: unit tests of its pieces, and ULogs read back by @foxglove/ulog (npm), a reader
# nobody here wrote: a scenario whose content is known, and a flown mission checked against its
# CSV log.
dc_add_test(ulog_tests SOURCES ulog_logger_test.cpp LIBS dc_core dc_msg)

add_executable(ulog_scenario ulog_scenario.cpp)
target_link_libraries(ulog_scenario PRIVATE dc_core dc_msg)
dc_host_target(ulog_scenario)

set(ULOG_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/ulog_check.sh)
add_test(NAME ulog.foxglove_reads_scenario
         COMMAND ${ULOG_CHECK} scenario ${PROJECT_SOURCE_DIR} $<TARGET_FILE:ulog_scenario>)
add_test(NAME ulog.foxglove_reads_flight
         COMMAND ${ULOG_CHECK} flight ${PROJECT_SOURCE_DIR} $<TARGET_FILE:dronecourse-sitl>)
set_tests_properties(ulog.foxglove_reads_scenario ulog.foxglove_reads_flight
                     PROPERTIES LABELS sim SKIP_RETURN_CODE 77 TIMEOUT 120)

# Bad --ulog use is refused with the reason.
set(EXPECT ${PROJECT_SOURCE_DIR}/tests/sim/expect_exit.sh)
add_test(NAME ulog.usage.unwritable COMMAND ${EXPECT} 2 "cannot write ULog '/nonexistent/dir/x.ulg'" --
         $<TARGET_FILE:dronecourse-sitl> --ulog /nonexistent/dir/x.ulg --time-limit 1)
add_test(NAME ulog.usage.with_batch COMMAND ${EXPECT} 2 "--batch cannot be combined with --console, --log, --ulog" --
         $<TARGET_FILE:dronecourse-sitl> --ulog x.ulg --batch 2)
set_tests_properties(ulog.usage.unwritable ulog.usage.with_batch PROPERTIES LABELS sim)
