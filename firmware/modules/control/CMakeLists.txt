add_library(dc_control_algo STATIC pid.cpp mixer.cpp velocity_controller.cpp attitude_controller.cpp rate_controller.cpp)
target_link_libraries(dc_control_algo PUBLIC dc_hal Eigen3::Eigen)
dc_firmware_target(dc_control_algo)
