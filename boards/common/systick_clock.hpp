#pragma once
#include <cstdint>

#include "hal/clock.hpp"

namespace boards {

// hal::Clock on a Cortex-M: SysTick interrupts at the scheduler's base rate and counts mission
// time; profile_ns() uses the DWT cycle counter when the core has a running one, and otherwise
// (QEMU does not model the DWT) SysTick ticks plus the current count within the tick, which
// resolves one core clock cycle as well.
class SysTickClock : public hal::Clock {
public:
    explicit SysTickClock(uint32_t core_hz);

    // Programs SysTick at tick_hz (the scheduler's base rate, read from its parameter) and
    // probes the cycle counter. Before start() the clock reads 0.
    void start(uint32_t tick_hz);
    // From the SysTick handler.
    void on_tick();

    uint64_t now_us() const override;
    uint64_t profile_ns() const override;

    // Ticks since start(), for the main loop to see that a new tick arrived.
    uint32_t ticks() const { return ticks_; }
    uint32_t tick_hz() const { return tick_hz_; }
    bool uses_cycle_counter() const { return use_dwt_; }

private:
    struct Reading {
        uint64_t ticks;
        uint32_t cycles_in_tick;
    };
    Reading read() const;

    uint32_t core_hz_;
    uint32_t tick_hz_;
    uint32_t reload_;  // core cycles per tick, minus one
    volatile uint32_t ticks_ = 0;
    bool use_dwt_ = false;
    // DWT CYCCNT wraps every 2^32 cycles (25 s at 168 MHz): extended to 64 bits on each read and
    // on each tick, so a wrap is never missed.
    mutable uint32_t dwt_last_ = 0;
    mutable uint32_t dwt_high_ = 0;
};

}  // namespace boards
