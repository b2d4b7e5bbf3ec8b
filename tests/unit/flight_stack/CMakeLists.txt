dc_add_test(test_flight_stack SOURCES flight_stack_test.cpp LIBS dc_flight_stack dc_app)
target_include_directories(test_flight_stack PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/module_support)
