# The simulator's side of the vehicle bus for HIL: the navigation node (IMU, position fix) and
# the ESC node the flight binary talks to over CAN.
add_library(dc_sim_hil STATIC sim_esc_node.cpp sim_nav_node.cpp)
target_link_libraries(dc_sim_hil PUBLIC dc_nav dc_esc dc_cyphal_types)
dc_host_target(dc_sim_hil)
