# Pieces of the SITL that need neither the simulator nor the firmware: command line, results,
# the truth-based referee.
add_library(dc_sitl_support STATIC options.cpp referee.cpp run_result.cpp)
target_include_directories(dc_sitl_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dc_sitl_support PUBLIC Eigen3::Eigen)
dc_host_target(dc_sitl_support)
