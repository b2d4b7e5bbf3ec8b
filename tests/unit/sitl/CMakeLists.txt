dc_add_test(sitl_support_tests SOURCES options_test.cpp referee_test.cpp LIBS dc_sitl_support)
