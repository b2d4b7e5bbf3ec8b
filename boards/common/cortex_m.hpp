#pragma once
#include <cstdint>

// Armv7-M system registers used by the boards (Architecture Reference Manual, B3). Own
// definitions instead of CMSIS: the handful we need, named as the manual names them.
namespace cortex_m {

inline volatile uint32_t& reg(uint32_t address) { return *reinterpret_cast<volatile uint32_t*>(address); }

// System Control Block.
constexpr uint32_t kScbIcsr = 0xE000ED04;
constexpr uint32_t kScbIcsrPendstset = 1u << 26;  // SysTick exception pending
constexpr uint32_t kScbVtor = 0xE000ED08;
constexpr uint32_t kScbCpacr = 0xE000ED88;  // coprocessor access: CP10/CP11 = the FPU
constexpr uint32_t kScbShpr3 = 0xE000ED20;  // priorities of PendSV (bits 16-23) and SysTick (24-31)
constexpr uint32_t kScbCfsr = 0xE000ED28;   // configurable fault status
constexpr uint32_t kScbHfsr = 0xE000ED2C;
constexpr uint32_t kScbMmfar = 0xE000ED34;
constexpr uint32_t kScbBfar = 0xE000ED38;
constexpr uint32_t kFpuFpccr = 0xE000EF34;

// SysTick.
constexpr uint32_t kSysTickCsr = 0xE000E010;
constexpr uint32_t kSysTickRvr = 0xE000E014;
constexpr uint32_t kSysTickCvr = 0xE000E018;
constexpr uint32_t kSysTickCsrEnable = 1u << 0;
constexpr uint32_t kSysTickCsrTickInt = 1u << 1;
constexpr uint32_t kSysTickCsrProcessorClock = 1u << 2;
constexpr uint32_t kSysTickCsrCountFlag = 1u << 16;
constexpr uint32_t kSysTickMaxReload = 0x00FFFFFF;

// Debug: the DWT cycle counter needs TRCENA in DEMCR.
constexpr uint32_t kDemcr = 0xE000EDFC;
constexpr uint32_t kDemcrTrcena = 1u << 24;
constexpr uint32_t kDwtCtrl = 0xE0001000;
constexpr uint32_t kDwtCyccnt = 0xE0001004;
constexpr uint32_t kDwtCtrlCyccntena = 1u << 0;
constexpr uint32_t kDwtCtrlNoCycCnt = 1u << 25;  // reads 1 when the counter is not implemented

// NVIC.
constexpr uint32_t kNvicIser = 0xE000E100;
constexpr uint32_t kNvicIcer = 0xE000E180;
constexpr uint32_t kNvicIpr = 0xE000E400;

inline void nvic_enable(uint32_t irq) { reg(kNvicIser + 4 * (irq / 32)) = 1u << (irq % 32); }
inline void nvic_disable(uint32_t irq) { reg(kNvicIcer + 4 * (irq / 32)) = 1u << (irq % 32); }
// Priority in the implemented upper bits (both boards implement 4 or more).
inline void nvic_set_priority(uint32_t irq, uint8_t priority) {
    *reinterpret_cast<volatile uint8_t*>(kNvicIpr + irq) = static_cast<uint8_t>(priority << 4);
}

inline void enable_interrupts() { __asm volatile("cpsie i" ::
                                                     : "memory"); }
inline void wait_for_interrupt() { __asm volatile("wfi" ::
                                                      : "memory"); }
inline void data_sync_barrier() { __asm volatile("dsb 0xF" ::
                                                     : "memory"); }
inline void instruction_sync_barrier() { __asm volatile("isb 0xF" ::
                                                            : "memory"); }

// Disables interrupts for the lifetime of the object and restores the previous PRIMASK, so it
// nests and is safe inside handlers.
class InterruptLock {
public:
    InterruptLock() {
        __asm volatile("mrs %0, primask"
                       : "=r"(saved_));
        __asm volatile("cpsid i" ::
                           : "memory");
    }
    ~InterruptLock() { __asm volatile("msr primask, %0" ::"r"(saved_)
                                      : "memory"); }
    InterruptLock(const InterruptLock&) = delete;
    InterruptLock& operator=(const InterruptLock&) = delete;

private:
    uint32_t saved_;
};

}  // namespace cortex_m
