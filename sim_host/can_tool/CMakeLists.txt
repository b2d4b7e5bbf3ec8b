# dronecourse-can: the capture inspection tool, and its reader/decoder as a library for tests
# and fuzzers.
add_library(dc_can_tool_lib STATIC can_log_reader.cpp transfer_decoder.cpp transfer_format.cpp capture_stats.cpp)
target_link_libraries(dc_can_tool_lib PUBLIC dc_cyphal dc_gimbal dc_hal)
dc_host_target(dc_can_tool_lib)

add_executable(dronecourse-can main.cpp)
target_link_libraries(dronecourse-can PRIVATE dc_can_tool_lib)
dc_host_target(dronecourse-can)
