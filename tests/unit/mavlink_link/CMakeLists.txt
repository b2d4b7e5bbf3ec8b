dc_add_test(mavlink_link_tests SOURCES telemetry_test.cpp commands_test.cpp param_protocol_test.cpp
            mission_protocol_test.cpp mavlink_module_test.cpp LIBS dc_mod_mavlink)
