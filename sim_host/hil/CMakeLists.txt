# The HIL executable: the mps2-an386 flight binary under QEMU, in lockstep with the simulator.
add_executable(dronecourse-hil eth_can_link.cpp fd_serial.cpp hil_csv.cpp hil_main.cpp hil_ulog.cpp hil_vehicle.cpp mavlink_bridge.cpp
               qemu_board.cpp)
target_link_libraries(dronecourse-hil PRIVATE dc_sim_can dc_sim_world dc_sitl dc_slcan dc_ethcan dc_can_network dc_can_network_params
                      dc_mavlink dc_sim_hal)
dc_host_target(dronecourse-hil)
set_target_properties(dronecourse-hil PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/sim_host)
