# Host side of the CAN network: virtual bus, capture writers, simulated Cyphal peripherals.
add_library(dc_sim_can STATIC virtual_bus.cpp capture.cpp sim_sonar_node.cpp sim_gimbal_node.cpp fault_plan.cpp
  sim_can_params.cpp)
target_link_libraries(dc_sim_can PUBLIC dc_cyphal dc_gimbal dc_hal dc_core)
dc_host_target(dc_sim_can)
