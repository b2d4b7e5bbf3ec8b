# Message structs of the flight stack's topics (uORB-like): plain data, one header per message.
add_library(dc_msg INTERFACE)
target_link_libraries(dc_msg INTERFACE dc_hal)
