# The ULog logger: unit tests of its pieces, and ULogs read back by @foxglove/ulog (npm), a reader
# nobody here wrote: a scenario whose content is known, and a flown mission checked against its
# CSV log, in SITL and on the ARM binary under QEMU.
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
# The ARM binary's ULog under QEMU (dronecourse-hil --ulog, semihosting), read back the same way.
add_test(NAME ulog.foxglove_reads_hil_hover
         COMMAND ${ULOG_CHECK} hil ${PROJECT_SOURCE_DIR} $<TARGET_FILE:dronecourse-hil>
                 ${PROJECT_SOURCE_DIR}/build/mps2-an386/boards/mps2-an386/dronecourse-mps2-an386.elf
                 $<TARGET_FILE:dronecourse-sitl>)
set_tests_properties(ulog.foxglove_reads_hil_hover PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 300)

# Bad --ulog use is refused with the reason.
set(EXPECT ${PROJECT_SOURCE_DIR}/tests/sim/expect_exit.sh)
add_test(NAME ulog.usage.unwritable COMMAND ${EXPECT} 2 "cannot write ULog '/nonexistent/dir/x.ulg'" --
         $<TARGET_FILE:dronecourse-sitl> --ulog /nonexistent/dir/x.ulg --time-limit 1)
add_test(NAME ulog.usage.with_batch COMMAND ${EXPECT} 2 "--batch cannot be combined with --console, --log, --ulog" --
         $<TARGET_FILE:dronecourse-sitl> --ulog x.ulg --batch 2)
# dronecourse-hil checks the file before it starts QEMU (no board image needed to refuse it).
add_test(NAME ulog.usage.hil_unwritable COMMAND ${EXPECT} 2 "cannot write ULog '/nonexistent/dir/x.ulg'" --
         $<TARGET_FILE:dronecourse-hil> --firmware /nonexistent.elf --ulog /nonexistent/dir/x.ulg)
set_tests_properties(ulog.usage.unwritable ulog.usage.with_batch ulog.usage.hil_unwritable PROPERTIES LABELS sim)
