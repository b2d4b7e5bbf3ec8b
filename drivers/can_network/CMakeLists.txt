# Every driver's configuration in one struct (header only; no parameters here: drivers do not
# include the firmware).
add_library(dc_can_network INTERFACE)
target_link_libraries(dc_can_network INTERFACE dc_cyphal dc_sonar dc_gimbal dc_nav dc_mag dc_can_sensors dc_esc dc_camera dc_telemetry)
