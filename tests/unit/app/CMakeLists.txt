dc_add_test(app_tests
  SOURCES alloc_counter.cpp flight_app_test.cpp zero_heap_test.cpp
  LIBS dc_app)
target_include_directories(app_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/unit/core)
