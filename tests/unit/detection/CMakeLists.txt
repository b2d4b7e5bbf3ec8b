dc_add_test(test_detection SOURCES pinhole_test.cpp detection_module_test.cpp ray_plane_test.cpp LIBS dc_mod_detection)
target_include_directories(test_detection PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/module_support)
