dc_add_test(ethcan_unit_tests SOURCES ethcan_test.cpp LIBS dc_ethcan)
