dc_add_test(can_network_tests SOURCES can_network_params_test.cpp ${PROJECT_SOURCE_DIR}/boards/common/lockstep_clock.cpp LIBS dc_can_network_params dc_cyphal)
