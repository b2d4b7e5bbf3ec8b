# SLCAN (Lawicel) codec and a hal::CanBus over a hal::Serial carrying it.
add_library(dc_slcan STATIC slcan_codec.cpp slcan_bus.cpp)
target_link_libraries(dc_slcan PUBLIC dc_hal)
dc_firmware_target(dc_slcan)
