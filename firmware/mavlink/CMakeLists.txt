# MAVLink 2 codec (framing, CRC, message table, payload layouts): pure logic on byte buffers, no
# topics and no I/O, so the link module, the tests and the fuzzer share it.
add_library(dc_mavlink STATIC crc_x25.cpp message_table.cpp parser.cpp encoder.cpp messages.cpp sha256.cpp
  signing.cpp)
target_link_libraries(dc_mavlink PUBLIC dc_hal)
target_include_directories(dc_mavlink PUBLIC ${PROJECT_SOURCE_DIR})
dc_firmware_target(dc_mavlink)
