# The CAN network's parameters and the drivers' configuration they describe: shared by every
# place that builds the object graph (the boards' main(), the SITL, the HIL executable), so it is
# built on the host as for the boards.
add_library(dc_can_network_params STATIC can_network_params.cpp)
target_link_libraries(dc_can_network_params PUBLIC dc_can_network dc_core)
dc_firmware_target(dc_can_network_params)
