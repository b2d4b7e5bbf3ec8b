dc_add_test(sim_hil_tests SOURCES vehicle_bus_test.cpp LIBS dc_sim_can)
target_include_directories(sim_hil_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/vehicle_bus)
