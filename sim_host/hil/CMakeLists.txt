# The simulator's side of the vehicle bus for HIL: the navigation node (IMU, position fix, magnetometer) and
# the ESC and camera nodes the flight binary talks to over CAN, and a ground station listening
# to its telemetry.
add_library(dc_sim_hil STATIC ground_station_node.cpp sim_camera_node.cpp sim_esc_node.cpp sim_nav_node.cpp)
target_link_libraries(dc_sim_hil PUBLIC dc_nav dc_mag dc_esc dc_camera dc_telemetry dc_cyphal_types)
dc_host_target(dc_sim_hil)

# The HIL executable: the mps2-an386 flight binary under QEMU, in lockstep with the simulator.
add_executable(dronecourse-hil fd_serial.cpp hil_main.cpp hil_vehicle.cpp qemu_board.cpp)
target_link_libraries(dronecourse-hil PRIVATE dc_sim_hil dc_sim_can dc_sim_world dc_sitl dc_slcan dc_can_network dc_can_network_params)
dc_host_target(dronecourse-hil)
set_target_properties(dronecourse-hil PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/sim_host)
