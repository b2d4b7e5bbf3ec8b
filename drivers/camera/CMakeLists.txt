add_library(dc_camera STATIC cyphal_camera.cpp)
target_link_libraries(dc_camera PUBLIC dc_cyphal_types)
dc_firmware_target(dc_camera)
