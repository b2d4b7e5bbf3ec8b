dc_add_test(test_control SOURCES mixer_test.cpp closed_loop_test.cpp LIBS dc_control_algo)
