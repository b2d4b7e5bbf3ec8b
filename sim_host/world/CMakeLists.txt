# The simulated world: ODE physics, vehicle, platform, truck and sensor models. Host only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
# ODE linked statically where the distribution ships libode.a (Debian's libode-dev does): calls
# into it skip the PLT and its code is not position-independent. The SITL's full mission: 1.5 %
# fewer instructions, 10 % fewer L1i misses, 0.97x CPU. libode.a leaves libccd and pthread to
# the link; Debian ships libccd only as libccd.so.2.
find_library(DC_ODE_STATIC NAMES libode.a HINTS ${ODE_LIBRARY_DIRS})
find_file(DC_CCD_LIBRARY NAMES libccd.so libccd.so.2 libccd.a HINTS ${ODE_LIBRARY_DIRS}
          PATHS /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib)
if(DC_ODE_STATIC AND DC_CCD_LIBRARY)
  find_package(Threads REQUIRED)
  add_library(dc_ode INTERFACE)
  target_include_directories(dc_ode INTERFACE ${ODE_INCLUDE_DIRS})
  target_compile_options(dc_ode INTERFACE ${ODE_CFLAGS_OTHER})
  target_link_libraries(dc_ode INTERFACE ${DC_ODE_STATIC} ${DC_CCD_LIBRARY} Threads::Threads)
else()
  add_library(dc_ode INTERFACE)
  target_link_libraries(dc_ode INTERFACE PkgConfig::ODE)
endif()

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
target_link_libraries(dc_sim_world PUBLIC dc_hal Eigen3::Eigen dc_ode)
dc_host_target(dc_sim_world)

add_executable(dc_sim_world_speed world_speed.cpp)
target_link_libraries(dc_sim_world_speed PRIVATE dc_sim_world)
dc_host_target(dc_sim_world_speed)
