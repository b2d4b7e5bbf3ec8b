add_library(dc_battery STATIC cyphal_battery.cpp)
target_link_libraries(dc_battery PUBLIC dc_cyphal_types)
dc_firmware_target(dc_battery)
