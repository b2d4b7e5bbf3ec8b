# Cyphal/CAN v1.0 transport and node: static memory, no dependency beyond hal/.
add_library(dc_cyphal STATIC
  crc16.cpp can_id.cpp transfer.cpp errors.cpp rx_session.cpp frame_parser.cpp
  heartbeat.cpp length_scalar.cpp node.cpp)
target_link_libraries(dc_cyphal PUBLIC dc_hal)
dc_firmware_target(dc_cyphal)

# The parameter table is separate so the transport can be unit-tested without the registry.
add_library(dc_cyphal_params STATIC cyphal_params.cpp)
target_link_libraries(dc_cyphal_params PUBLIC dc_hal)
target_include_directories(dc_cyphal_params PUBLIC ${PROJECT_SOURCE_DIR})
dc_firmware_target(dc_cyphal_params)
if(TARGET dc_core)
  target_link_libraries(dc_cyphal_params PUBLIC dc_core)
endif()
