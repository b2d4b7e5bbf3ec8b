dc_add_test(test_control SOURCES mixer_test.cpp closed_loop_test.cpp control_module_test.cpp pid_test.cpp
  attitude_controller_test.cpp rate_controller_test.cpp range_rate_test.cpp
  LIBS dc_mod_control dc_mod_land_detector)
target_include_directories(test_control PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/module_support)
