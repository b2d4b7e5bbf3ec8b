add_library(dc_gimbal_algo STATIC pointing.cpp)
target_link_libraries(dc_gimbal_algo PUBLIC dc_hal Eigen3::Eigen)
dc_firmware_target(dc_gimbal_algo)
