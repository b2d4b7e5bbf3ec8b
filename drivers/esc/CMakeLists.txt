add_library(dc_esc STATIC cyphal_motors.cpp)
target_link_libraries(dc_esc PUBLIC dc_cyphal_types)
dc_firmware_target(dc_esc)
