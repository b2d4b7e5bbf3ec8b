#include "sim_host/hal/sim_clock.hpp"

#include <chrono>

#include <gtest/gtest.h>

namespace {

uint64_t steady_ns() {
    return static_cast<uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
            .count());
}

// The profiling clock (the time-stamp counter scaled against steady_clock) never goes backwards
// and measures the time steady_clock does: over 30 ms, read 200 000 times (its scale re-taken
// dozens of times), its span is the steady clock's within a wide band (a preempted reading moves
// a scale; the band is not a speed limit, only "the same clock").
TEST(SimClock, ProfileTimeIsMonotonicAndSteadyTime) {
    simhal::SimClock clock;
    const uint64_t steady0 = steady_ns();
    const uint64_t profile0 = clock.profile_ns();
    uint64_t last = profile0;
    int readings = 0;
    while (steady_ns() - steady0 < 30000000u || readings < 200000) {
        const uint64_t t = clock.profile_ns();
        ASSERT_GE(t, last) << "reading " << readings;
        last = t;
        ++readings;
    }
    const double steady_span = static_cast<double>(steady_ns() - steady0);
    const double profile_span = static_cast<double>(clock.profile_ns() - profile0);
    EXPECT_GT(profile_span, 0.5 * steady_span);
    EXPECT_LT(profile_span, 2.0 * steady_span);
    EXPECT_EQ(clock.now_us(), 0u) << "mission time is the simulator's alone";
}

}  // namespace
