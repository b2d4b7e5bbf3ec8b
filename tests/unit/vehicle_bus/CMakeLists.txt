dc_add_test(vehicle_bus_tests SOURCES cyphal_nav_test.cpp cyphal_motors_test.cpp cyphal_camera_test.cpp cyphal_mag_test.cpp LIBS dc_nav dc_mag dc_esc dc_camera dc_sim_can)
