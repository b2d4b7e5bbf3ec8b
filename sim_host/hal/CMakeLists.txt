# Host implementations of the hal/ interfaces for SITL.
add_library(dc_sim_hal STATIC sim_clock.cpp stdio_serial.cpp udp_links.cpp)
target_link_libraries(dc_sim_hal PUBLIC dc_hal)
dc_host_target(dc_sim_hal)
