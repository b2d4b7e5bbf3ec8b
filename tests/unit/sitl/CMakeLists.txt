dc_add_test(sitl_support_tests SOURCES batch_workers_test.cpp estimation_score_test.cpp options_test.cpp referee_test.cpp outcome_test.cpp LIBS dc_sitl_support)
dc_add_test(sitl_estimate_input_tests SOURCES estimate_input_test.cpp LIBS dc_sitl)
dc_add_test(sitl_fault_tests SOURCES gimbal_offline_test.cpp LIBS dc_sitl)
dc_add_test(sitl_sensor_tests SOURCES baro_topic_test.cpp LIBS dc_sitl)
