dc_add_test(test_estimator SOURCES estimator_test.cpp LIBS dc_estimator_algo)
