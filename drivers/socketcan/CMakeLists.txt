# SocketCAN exists only on Linux hosts; boards never build it.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND NOT CMAKE_CROSSCOMPILING)
  add_library(dc_socketcan STATIC socketcan_bus.cpp)
  target_link_libraries(dc_socketcan PUBLIC dc_hal)
  dc_firmware_target(dc_socketcan)
endif()
