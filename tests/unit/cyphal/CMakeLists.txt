dc_add_test(cyphal_unit_tests
  SOURCES crc_id_test.cpp serialization_test.cpp rx_session_test.cpp node_test.cpp node_limits_test.cpp
  LIBS dc_cyphal)
