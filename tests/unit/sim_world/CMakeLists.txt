dc_add_test(sim_world_tests
  SOURCES
    rng_test.cpp
    frames_test.cpp
    quadrotor_test.cpp
  LIBS dc_sim_world)
