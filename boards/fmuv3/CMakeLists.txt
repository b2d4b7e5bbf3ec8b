# Pixhawk FMUv3-class flight controller: STM32F427VI, 2 MiB flash, 192 KiB SRAM + 64 KiB CCM,
# bxCAN1 on PD0/PD1, console on UART7. Builds and links here; runs on the hardware.
add_subdirectory(${PROJECT_SOURCE_DIR}/boards/common ${CMAKE_BINARY_DIR}/boards/common)

add_executable(dronecourse-fmuv3
  bxcan.cpp
  bxcan_timing.cpp
  clock_tree.cpp
  iwdg.cpp
  stm32_flash_sector.cpp
  main.cpp
  usart.cpp
  vectors.cpp
)
target_link_libraries(dronecourse-fmuv3 PRIVATE dc_board_common)
dc_firmware_target(dronecourse-fmuv3)
# Flash for the image: 2 MiB less the two 128 KiB parameter sectors. RAM: 192 KiB SRAM (+ 64 KiB CCM
# holding the stack, reported apart).
dc_board_image(dronecourse-fmuv3 ${CMAKE_CURRENT_SOURCE_DIR}/linker.ld 1792 192)
