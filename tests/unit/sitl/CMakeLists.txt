dc_add_test(sitl_options_tests SOURCES options_test.cpp LIBS dc_sitl_options)
