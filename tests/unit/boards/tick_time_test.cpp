#include "boards/common/tick_time.hpp"

#include <gtest/gtest.h>

namespace {

using boards::scale;
using boards::tick_time;

constexpr uint32_t kCore = 168000000;  // fmuv3
constexpr uint32_t kTick = 250;
constexpr uint32_t kCyclesPerTick = kCore / kTick;  // 672000

TEST(TickTime, HandDerivedValues) {
    // 3 ticks of 4 ms plus 168 cycles (1 us) = 12.001 ms.
    EXPECT_EQ(tick_time(3, 168, kTick, kCore, 1000000), 12001u);
    EXPECT_EQ(tick_time(3, 168, kTick, kCore, 1000000000), 12001000u);
    // mps2: 25 MHz, 40 ns a cycle.
    EXPECT_EQ(tick_time(0, 1, 250, 25000000, 1000000000), 40u);
}

// One year of ticks in nanoseconds: 365 x 86400 x 1e9 = 31 536 000 000 000 000 ns, far past the
// 110 s at which a naive ticks * 1e9 * cycles product would overflow.
TEST(TickTime, NoOverflowOverAYear) {
    const uint64_t ticks_per_year = 365ull * 86400 * kTick;
    EXPECT_EQ(tick_time(ticks_per_year, 0, kTick, kCore, 1000000000), 31536000000000000ull);
    // The cycle counter path: 2^40 cycles at 168 MHz, 6544.7 s: floor(2^40 * 1e9 / 168e6)
    // = 6544712070095 ns (exact integer arithmetic, e.g. Python's //).
    EXPECT_EQ(scale(1ull << 40, 1000000000u, kCore), 6544712070095ull);
}

// Across a tick boundary the time never goes back and steps by exactly one cycle.
TEST(TickTime, MonotonicAcrossTickBoundaries) {
    for (uint64_t t : {0ull, 1ull, 249ull, 250ull, 1000000ull}) {
        const uint64_t end_of_tick = tick_time(t, kCyclesPerTick - 1, kTick, kCore, 1000000000);
        const uint64_t next_tick = tick_time(t + 1, 0, kTick, kCore, 1000000000);
        EXPECT_LT(end_of_tick, next_tick);
        EXPECT_LE(next_tick - end_of_tick, 6u);  // one 168 MHz cycle is 5.95 ns
    }
}

}  // namespace
