dc_add_test(estimator_tests SOURCES attitude_filter_test.cpp position_filter_test.cpp estimator_module_test.cpp
  LIBS dc_estimator)
