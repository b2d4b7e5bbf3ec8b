// Vector table of the STM32F427 (91 external interrupts, RM0090 table 62). Built by a constexpr
// function so only the used entries need naming; every other one reports an unexpected
// interrupt through the fault handler.
#include <cstdint>

#include "boards/common/startup.hpp"
#include "boards/fmuv3/stm32f4_regs.hpp"

extern "C" {
extern uint32_t _estack;
void board_systick_handler();
void board_uart7_handler();
void board_usart2_handler();
void board_can1_tx_handler();
void board_can1_rx0_handler();
void board_can1_sce_handler();
}

namespace {

using Handler = void (*)();
constexpr uint32_t kSystemHandlers = 15;  // exceptions 1..15 after the initial stack pointer

struct VectorTable {
    uint32_t* initial_sp;
    Handler handlers[kSystemHandlers + stm32::irq::kCount];
};

constexpr VectorTable make_vector_table() {
    VectorTable t{&_estack, {}};
    for (Handler& h : t.handlers) h = &dc_fault_handler;
    const uint32_t reserved[] = {7, 8, 9, 10, 13};
    for (uint32_t r : reserved) t.handlers[r - 1] = nullptr;
    t.handlers[1 - 1] = &dc_reset_handler;
    t.handlers[15 - 1] = &board_systick_handler;
    t.handlers[kSystemHandlers + stm32::irq::kUart7] = &board_uart7_handler;
    t.handlers[kSystemHandlers + stm32::irq::kUsart2] = &board_usart2_handler;
    t.handlers[kSystemHandlers + stm32::irq::kCan1Tx] = &board_can1_tx_handler;
    t.handlers[kSystemHandlers + stm32::irq::kCan1Rx0] = &board_can1_rx0_handler;
    t.handlers[kSystemHandlers + stm32::irq::kCan1Sce] = &board_can1_sce_handler;
    return t;
}

}  // namespace

extern "C" __attribute__((section(".isr_vector"), used)) const VectorTable dc_vector_table = make_vector_table();
