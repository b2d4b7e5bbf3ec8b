dc_add_test(slcan_unit_tests SOURCES slcan_test.cpp LIBS dc_slcan)
