# Host side of the CAN network: virtual bus, capture writers, fault plan, and every simulated
# Cyphal peripheral (sonar, gimbal, the navigation node with IMU, position fix and magnetometer,
# the ESCs, the camera, every registered CAN sensor's node (sim_peripheral.hpp), and a ground
# station listening to the telemetry), for SITL and HIL alike.
add_library(dc_sim_can STATIC virtual_bus.cpp capture.cpp fault_plan.cpp
  sim_sonar_node.cpp sim_gimbal_node.cpp sim_nav_node.cpp sim_esc_node.cpp sim_camera_node.cpp
  ground_station_node.cpp)
target_link_libraries(dc_sim_can PUBLIC dc_cyphal dc_gimbal dc_nav dc_mag dc_can_sensors dc_esc dc_camera dc_telemetry dc_cyphal_types
  dc_can_network dc_hal dc_core dc_sim_world)
dc_host_target(dc_sim_can)
