add_library(dc_control_algo STATIC pid.cpp mixer.cpp velocity_controller.cpp attitude_controller.cpp rate_controller.cpp range_rate.cpp)
target_link_libraries(dc_control_algo PUBLIC dc_hal Eigen3::Eigen)
dc_firmware_target(dc_control_algo)

add_library(dc_mod_control STATIC control_module.cpp)
target_link_libraries(dc_mod_control PUBLIC dc_control_algo dc_flight_topics)
dc_firmware_target(dc_mod_control)
