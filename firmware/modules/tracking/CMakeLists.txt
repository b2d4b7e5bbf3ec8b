# Kalman filter and the target model: header-only maths.
add_library(dc_tracking_algo INTERFACE)
target_link_libraries(dc_tracking_algo INTERFACE dc_hal Eigen3::Eigen)
target_compile_definitions(dc_tracking_algo INTERFACE EIGEN_NO_MALLOC)

# The tracker task.
add_library(dc_mod_tracking STATIC target_tracker.cpp)
target_link_libraries(dc_mod_tracking PUBLIC dc_tracking_algo dc_flight_topics)
dc_firmware_target(dc_mod_tracking)
