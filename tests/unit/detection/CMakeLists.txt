dc_add_test(test_detection SOURCES pinhole_test.cpp LIBS dc_detection_algo)
