add_library(dc_nav STATIC cyphal_nav.cpp)
target_link_libraries(dc_nav PUBLIC dc_cyphal_types)
dc_firmware_target(dc_nav)
