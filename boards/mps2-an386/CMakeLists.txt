# MPS2 AN386: the Cortex-M4F board that qemu-system-arm -M mps2-an386 emulates.
add_subdirectory(${PROJECT_SOURCE_DIR}/boards/common ${CMAKE_BINARY_DIR}/boards/common)

add_executable(dronecourse-mps2-an386
  can_link.cpp
  cmsdk_uart.cpp
  cmsdk_watchdog.cpp
  lan9118_can_bus.cpp
  main.cpp
  vectors.cpp
)
target_link_libraries(dronecourse-mps2-an386 PRIVATE dc_board_common dc_slcan dc_ethcan)
dc_firmware_target(dronecourse-mps2-an386)
# The QEMU development board, never flown: its image has the debug console commands (`hang`).
target_compile_definitions(dronecourse-mps2-an386 PRIVATE DC_DEBUG_COMMANDS=1)
# SSRAM1 (4 MiB) stands in for flash; SSRAM2/3 (4 MiB) is RAM.
dc_board_image(dronecourse-mps2-an386 ${CMAKE_CURRENT_SOURCE_DIR}/linker.ld 4096 4096)
