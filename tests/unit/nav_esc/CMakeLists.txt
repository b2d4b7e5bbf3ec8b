dc_add_test(nav_esc_tests SOURCES cyphal_nav_test.cpp cyphal_motors_test.cpp LIBS dc_nav dc_esc dc_sim_can)
