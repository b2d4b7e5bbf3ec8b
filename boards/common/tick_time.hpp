#pragma once
#include <cstdint>

namespace boards {

// a * b / d in 64 bits without overflowing the product for any a a board meets (b, d < 2^32):
// the whole part and the remainder are scaled separately. A plain a * b overflows after
// 2^64 / 1e9 ns-cycles, 110 s of a 168 MHz cycle counter.
constexpr uint64_t scale(uint64_t a, uint32_t b, uint32_t d) { return (a / d) * b + (a % d) * b / d; }

// Time since start from whole SysTick periods plus the core cycles counted in the current one,
// in units of 1/unit_per_s seconds (1e6: microseconds, 1e9: nanoseconds).
constexpr uint64_t tick_time(uint64_t ticks, uint32_t cycles_in_tick, uint32_t tick_hz, uint32_t core_hz,
                             uint32_t unit_per_s) {
    return scale(ticks, unit_per_s, tick_hz) + scale(cycles_in_tick, unit_per_s, core_hz);
}

}  // namespace boards
