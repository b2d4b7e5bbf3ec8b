dc_add_test(test_tracking SOURCES kalman_filter_test.cpp target_tracker_test.cpp track_prediction_test.cpp LIBS dc_mod_tracking)
target_include_directories(test_tracking PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/module_support)
