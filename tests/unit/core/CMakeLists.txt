dc_add_test(core_tests
  SOURCES
    console_test.cpp
    crc32_test.cpp
    format_test.cpp
    param_storage_test.cpp
    param_set_test.cpp
    params_test.cpp
    scheduler_test.cpp
    topic_test.cpp
    console_line_editing_test.cpp
    log_and_buffers_test.cpp
    param_command_test.cpp
    param_table_limits_test.cpp
    shell_commands_test.cpp
  LIBS dc_core)
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
