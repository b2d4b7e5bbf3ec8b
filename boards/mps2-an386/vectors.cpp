// Vector table of the MPS2 AN386 (Cortex-M4F, 32 external interrupts in QEMU's model; UARTn
// receive is IRQ 2n and transmit IRQ 2n+1 for UART0..2, per the AN386 application note).
#include <cstdint>

#include "boards/common/startup.hpp"

extern "C" {
extern uint32_t _estack;
void board_systick_handler();
void board_nmi_handler();
void board_uart0_rx_handler();
void board_uart0_tx_handler();
void board_uart1_rx_handler();
void board_uart1_tx_handler();
void board_uart2_rx_handler();
void board_uart2_tx_handler();
void board_ethernet_handler();
}

namespace {
using Handler = void (*)();
constexpr int kExternalIrqs = 32;
constexpr int kSystemVectors = 16;
}  // namespace

#define FAULT reinterpret_cast<Handler>(&dc_fault_handler)

extern "C" __attribute__((section(".isr_vector"), used)) const Handler dc_vector_table[kSystemVectors + kExternalIrqs] = {
    reinterpret_cast<Handler>(&_estack),
    reinterpret_cast<Handler>(&dc_reset_handler),
    &board_nmi_handler,  // NMI: the watchdog's first expiry
    FAULT,               // HardFault
    FAULT,               // MemManage
    FAULT,               // BusFault
    FAULT,               // UsageFault
    nullptr, nullptr, nullptr, nullptr,
    FAULT,  // SVCall (unused)
    FAULT,  // DebugMonitor
    nullptr,
    FAULT,  // PendSV (unused)
    &board_systick_handler,
    // External interrupts.
    &board_uart0_rx_handler,                                                                 // 0  UART0 RX
    &board_uart0_tx_handler,                                                                 // 1  UART0 TX
    &board_uart1_rx_handler,                                                                 // 2  UART1 RX
    &board_uart1_tx_handler,                                                                 // 3  UART1 TX
    &board_uart2_rx_handler,                                                                 // 4  UART2 RX
    &board_uart2_tx_handler,                                                                 // 5  UART2 TX
    FAULT, FAULT, FAULT, FAULT,                                                              // 6..9
    FAULT, FAULT, FAULT, &board_ethernet_handler, FAULT, FAULT, FAULT, FAULT, FAULT, FAULT,  // 10..19: 13 Ethernet
    FAULT, FAULT, FAULT, FAULT, FAULT, FAULT, FAULT, FAULT, FAULT, FAULT,                    // 20..29
    FAULT, FAULT,                                                                            // 30..31
};
