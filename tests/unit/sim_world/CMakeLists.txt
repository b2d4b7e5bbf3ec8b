dc_add_test(sim_world_tests
  SOURCES
    rng_test.cpp
    frames_test.cpp
    quadrotor_test.cpp
    sonar_test.cpp
    camera_test.cpp
    truck_test.cpp
    simulation_test.cpp
    params_test.cpp
    magnetometer_test.cpp
    position_fix_delay_test.cpp
    closed_loop_test.cpp
    wind_test.cpp
  LIBS dc_sim_world)
