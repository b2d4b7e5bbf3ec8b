add_library(dc_detection_algo STATIC pinhole.cpp ray_plane.cpp bed_plane.cpp)
target_link_libraries(dc_detection_algo PUBLIC dc_hal Eigen3::Eigen)
dc_firmware_target(dc_detection_algo)

add_library(dc_mod_detection STATIC detection_module.cpp)
target_link_libraries(dc_mod_detection PUBLIC dc_detection_algo dc_flight_topics)
dc_firmware_target(dc_mod_detection)
