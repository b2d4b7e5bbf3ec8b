#pragma once
#include <cstddef>
#include <cstdint>

// Start-up and fault handling shared by the Cortex-M4F boards. Each board provides its own
// vector table (its interrupt count differs) pointing at these handlers.
extern "C" {
// Reset: FPU on, .data copied, .bss zeroed, stack painted, static constructors run, main().
[[noreturn]] void dc_reset_handler();
// HardFault, MemManage, BusFault, UsageFault, NMI and every unexpected interrupt.
[[noreturn]] void dc_fault_handler();
}

namespace boards {

// Written by each board: sends text to its console UART by polling, with interrupts off, so a
// fault report gets out even when the interrupt-driven driver is what broke.
void panic_write(const char* text);

// Reports the reason and stops (a debugger can still attach). Used by the fault handler,
// __assert_func and the runtime traps.
[[noreturn]] void panic(const char* reason);

// Deepest stack use since reset, from the paint pattern the reset handler leaves below the
// initial stack pointer.
size_t stack_high_water_bytes();
size_t stack_size_bytes();

}  // namespace boards
