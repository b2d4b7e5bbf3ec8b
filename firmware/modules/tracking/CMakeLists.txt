# Kalman filter and the target models: the maths, no tasks.
add_library(dc_tracking_algo STATIC turn_model.cpp)
target_link_libraries(dc_tracking_algo PUBLIC dc_hal Eigen3::Eigen)
target_compile_definitions(dc_tracking_algo PUBLIC EIGEN_NO_MALLOC)
dc_firmware_target(dc_tracking_algo)

# The tracker task.
add_library(dc_mod_tracking STATIC tracking_module.cpp)
target_link_libraries(dc_mod_tracking PUBLIC dc_tracking_algo dc_flight_topics)
dc_firmware_target(dc_mod_tracking)
