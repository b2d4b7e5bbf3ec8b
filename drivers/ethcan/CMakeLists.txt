# CAN frames carried in raw Ethernet frames (the QEMU board's fast HIL link): the format's codec.
add_library(dc_ethcan STATIC ethcan_codec.cpp)
target_link_libraries(dc_ethcan PUBLIC dc_hal)
dc_firmware_target(dc_ethcan)
