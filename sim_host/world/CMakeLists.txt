# The simulated world: ODE physics, vehicle, platform, truck and sensor models. Host only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

add_library(dc_sim_world STATIC
  rng.cpp
  world.cpp
  quadrotor.cpp
)
target_include_directories(dc_sim_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dc_sim_world PUBLIC dc_hal Eigen3::Eigen PkgConfig::ODE)
dc_host_target(dc_sim_world)
