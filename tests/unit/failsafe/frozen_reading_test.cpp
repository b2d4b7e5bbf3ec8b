#include <gtest/gtest.h>

#include <random>

#include "firmware/modules/failsafe/frozen_reading.hpp"

using failsafe::FrozenReading;

namespace {

FrozenReading detector(float max_s, float max_climb_m) {
    FrozenReading f;
    FrozenReading::Config c;
    c.max_s = max_s;
    c.max_climb_m = max_climb_m;
    f.configure(c);
    return f;
}

}  // namespace

// A sound sonar over flat ground, level: the same range to a centimetre, never the same bits.
// 10^5 readings (20 Hz, 83 min) with 1 mm of noise: never stuck.
TEST(FrozenReading, NoisyReadingsAreNeverStuck) {
    FrozenReading f = detector(3.f, 0.3f);
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.f, 0.001f);
    for (uint64_t k = 0; k < 100000; ++k) {
        f.add(k * 50000u, 3.5f + noise(rng), true, 3.5f);
        ASSERT_FALSE(f.stuck()) << k;
    }
}

// Level: the time rule. At 20 Hz, the run from the first of the repeated readings reaches 3 s
// at the 61st (60 intervals of 50 ms), not at the 60th.
TEST(FrozenReading, OneReadingRepeatedForMaxTimeIsStuck) {
    FrozenReading f = detector(3.f, 0.3f);
    for (uint64_t k = 0; k < 60; ++k) {
        f.add(1000000u + k * 50000u, 2.75f, true, 3.5f);
        EXPECT_FALSE(f.stuck()) << k;
    }
    f.add(1000000u + 60u * 50000u, 2.75f, true, 3.5f);
    EXPECT_TRUE(f.stuck());
    EXPECT_FLOAT_EQ(f.run_s(), 3.f);
    // A new value ends the run.
    f.add(1000000u + 61u * 50000u, 2.76f, true, 3.5f);
    EXPECT_FALSE(f.stuck());
}

// Sinking at 1 m/s: the range must fall with the height; a reading that stays is stuck once the
// height has changed by 0.3 m (the 7th reading, 0.30 m down), long before 3 s.
TEST(FrozenReading, OneReadingWhileTheHeightChangesIsStuckAtOnce) {
    FrozenReading f = detector(3.f, 0.3f);
    for (int k = 0; k < 6; ++k) {
        f.add(static_cast<uint64_t>(k) * 50000u, 1.9f, true, 3.5f - 0.05f * static_cast<float>(k));
        EXPECT_FALSE(f.stuck()) << k;
    }
    f.add(6u * 50000u, 1.9f, true, 3.5f - 0.3001f);
    EXPECT_TRUE(f.stuck());
}

// Out of range ("no echo", valid false) may be one fixed value: it neither starts a run nor
// breaks one; and max_s 0 watches nothing.
TEST(FrozenReading, OutOfRangeReadingsAndOffAreIgnored) {
    FrozenReading f = detector(3.f, 0.3f);
    for (uint64_t k = 0; k < 200; ++k) f.add(k * 50000u, 10.f, false, 3.5f);
    EXPECT_FALSE(f.stuck());
    f.add(0, 2.f, true, 3.5f);
    f.add(1500000u, 10.f, false, 3.5f);
    f.add(3000000u, 2.f, true, 3.5f);
    EXPECT_TRUE(f.stuck());
    FrozenReading off = detector(0.f, 0.3f);
    for (uint64_t k = 0; k < 200; ++k) off.add(k * 50000u, 2.f, true, 3.5f - 0.01f * static_cast<float>(k));
    EXPECT_FALSE(off.stuck());
}
