add_library(dc_mavlink_logic STATIC telemetry.cpp param_protocol.cpp commands.cpp mission_protocol.cpp link.cpp)
target_link_libraries(dc_mavlink_logic PUBLIC dc_mavlink dc_msg dc_core)
dc_firmware_target(dc_mavlink_logic)

add_library(dc_mod_mavlink STATIC mavlink_module.cpp)
target_link_libraries(dc_mod_mavlink PUBLIC dc_mavlink_logic dc_flight_topics)
dc_firmware_target(dc_mod_mavlink)
