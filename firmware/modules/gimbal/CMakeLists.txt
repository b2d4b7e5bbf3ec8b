add_library(dc_gimbal_algo STATIC gimbal_pointer.cpp pointing.cpp yaw_hold.cpp)
target_link_libraries(dc_gimbal_algo PUBLIC dc_hal Eigen3::Eigen)
dc_firmware_target(dc_gimbal_algo)

add_library(dc_mod_gimbal STATIC gimbal_module.cpp)
target_link_libraries(dc_mod_gimbal PUBLIC dc_gimbal_algo dc_tracking_algo dc_flight_topics)
dc_firmware_target(dc_mod_gimbal)
