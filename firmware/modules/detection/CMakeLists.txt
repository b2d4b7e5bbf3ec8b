add_library(dc_detection_algo STATIC pinhole.cpp)
target_link_libraries(dc_detection_algo PUBLIC dc_hal Eigen3::Eigen)
dc_firmware_target(dc_detection_algo)
