dc_add_test(sim_can_unit_tests
  SOURCES virtual_bus_test.cpp fault_round_trip_test.cpp sim_nodes_test.cpp fault_plan_bridge_test.cpp
  LIBS dc_sim_can dc_sonar dc_gimbal dc_core)
