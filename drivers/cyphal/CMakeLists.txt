# Cyphal/CAN v1.0 transport and node: static memory, no dependency beyond hal/.
add_library(dc_cyphal STATIC
  crc16.cpp can_id.cpp transfer.cpp errors.cpp rx_session.cpp frame_parser.cpp
  heartbeat.cpp length_scalar.cpp node.cpp)
target_link_libraries(dc_cyphal PUBLIC dc_hal)
dc_firmware_target(dc_cyphal)
