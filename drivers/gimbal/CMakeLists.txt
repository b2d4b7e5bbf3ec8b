add_library(dc_gimbal STATIC cyphal_gimbal.cpp gimbal_types.cpp)
target_link_libraries(dc_gimbal PUBLIC dc_cyphal)
dc_firmware_target(dc_gimbal)
