# The simulated world: ODE physics, vehicle, platform, truck and sensor models. Host only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

add_library(dc_sim_world STATIC
  rng.cpp
  world.cpp
  quadrotor.cpp
  platform.cpp
  figure_eight.cpp
  truck.cpp
  imu_model.cpp
  position_fix_model.cpp
  battery_model.cpp
  baro_model.cpp
  magnetometer_model.cpp
  sonar_model.cpp
  camera_model.cpp
  gimbal_model.cpp
  turbulence.cpp
  sim_params.cpp
  simulation.cpp
)
target_include_directories(dc_sim_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dc_sim_world PUBLIC dc_hal Eigen3::Eigen PkgConfig::ODE)
dc_host_target(dc_sim_world)

add_executable(dc_sim_world_speed world_speed.cpp)
target_link_libraries(dc_sim_world_speed PRIVATE dc_sim_world)
dc_host_target(dc_sim_world_speed)
