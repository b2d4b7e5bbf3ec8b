add_library(dc_mag STATIC cyphal_mag.cpp)
target_link_libraries(dc_mag PUBLIC dc_cyphal_types)
dc_firmware_target(dc_mag)
