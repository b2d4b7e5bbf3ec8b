if(TARGET dc_socketcan)
  dc_add_test(socketcan_unit_tests SOURCES socketcan_test.cpp LIBS dc_socketcan)
endif()
