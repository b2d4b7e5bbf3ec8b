# Host tests of the board code that touches no register: bxCAN bit timing and register images,
# the interrupt-to-main-loop rings, the UARTs' transmit modes, the UART divisors, the SysTick
# time arithmetic, the HIL lockstep clock, the two-sector parameter store (on a fake NOR flash, cut
# at every byte), the semihosting ULog's flushing buffer.
find_package(Threads REQUIRED)
dc_add_test(boards_unit_tests
  SOURCES
    bxcan_images_test.cpp
    bxcan_timing_test.cpp
    lockstep_clock_test.cpp
    dual_sector_param_store_test.cpp
    flushing_sink_test.cpp
    spsc_ring_test.cpp
    tick_time_test.cpp
    uart_rings_test.cpp
    usart_divisor_test.cpp
    ${PROJECT_SOURCE_DIR}/boards/fmuv3/bxcan_timing.cpp
    ${PROJECT_SOURCE_DIR}/boards/common/lockstep_clock.cpp
    ${PROJECT_SOURCE_DIR}/boards/common/dual_sector_param_store.cpp
    ${PROJECT_SOURCE_DIR}/boards/common/uart_transmit.cpp
  LIBS dc_cyphal dc_core dc_hal Threads::Threads)
