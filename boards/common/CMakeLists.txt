# Code shared by the Cortex-M4F boards: start-up, runtime traps, SysTick clock, rings, the CAN
# stack, the board console command, the semihosting ULog (network/ is built on the host too). Added by each board's CMakeLists.txt (cross builds only).
add_library(dc_board_common STATIC
  board_command.cpp
  can_stack.cpp
  lockstep_clock.cpp
  reboot_command.cpp
  runtime.cpp
  dual_sector_param_store.cpp
  startup.cpp
  systick_clock.cpp
  uart_transmit.cpp
  watchdog.cpp
  hang_command.cpp
  semihosting.cpp
  ulog_command.cpp
)
# reset.c is C (C++ may not call main()); dc_firmware_target's option list includes C++-only
# warnings, so it gets the same discipline spelled out for C.
add_library(dc_board_reset OBJECT reset.c)
target_compile_options(dc_board_reset PRIVATE -Wall -Wextra -Wpedantic -Werror -Wshadow -Wcast-align)
target_sources(dc_board_common PRIVATE $<TARGET_OBJECTS:dc_board_reset>)
target_link_libraries(dc_board_common PUBLIC dc_app dc_can_network dc_can_network_params dc_camera dc_telemetry dc_esc dc_nav dc_mag dc_battery dc_core dc_hal)
dc_firmware_target(dc_board_common)
include(${CMAKE_CURRENT_SOURCE_DIR}/board_image.cmake)
