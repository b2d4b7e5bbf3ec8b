#include "boards/fmuv3/bxcan_timing.hpp"

#include <gtest/gtest.h>

namespace {

using fmuv3::BxcanTiming;
using fmuv3::compute_bxcan_timing;

// The bit rate the hardware will actually run at, computed from the register fields.
uint32_t resulting_bitrate(uint32_t pclk_hz, const BxcanTiming& t) { return pclk_hz / (t.prescaler * t.quanta_per_bit()); }

// FMUv3: APB1 = 42 MHz. 42 = BRP x quanta with 8..25 quanta: BRP 2 x 21 (best sample point
// 17/21 = 81.0 %) or BRP 3 x 14 (12/14 = 85.7 % or 13/14 = 92.9 %). Closest to 87.5 %: BRP 3,
// BS1 11, BS2 2, so CAN_BTR = (0 << 24) | (1 << 20) | (10 << 16) | 2 = 0x001A0002.
TEST(BxcanTiming, OneMegabitFrom42MHzIsBrp3Bs1_11Bs2_2) {
    BxcanTiming t;
    ASSERT_TRUE(compute_bxcan_timing(42000000, 1000000, t));
    EXPECT_EQ(t.prescaler, 3u);
    EXPECT_EQ(t.bs1, 11u);
    EXPECT_EQ(t.bs2, 2u);
    EXPECT_EQ(t.sjw, 1u);
    EXPECT_EQ(t.sample_point_permille(), 857u);
    EXPECT_EQ(t.btr(), 0x001A0002u);
    EXPECT_EQ(resulting_bitrate(42000000, t), 1000000u);
}

// 42 MHz / 250 kbit/s = 168 = 21 x 8: 7/8 = 87.5 % exactly (BS1 6, BS2 1) beats 14 quanta (85.7 %).
TEST(BxcanTiming, QuarterMegabitFrom42MHzHitsTheTargetSamplePointExactly) {
    BxcanTiming t;
    ASSERT_TRUE(compute_bxcan_timing(42000000, 250000, t));
    EXPECT_EQ(t.prescaler, 21u);
    EXPECT_EQ(t.bs1, 6u);
    EXPECT_EQ(t.bs2, 1u);
    EXPECT_EQ(t.sample_point_permille(), 875u);
    EXPECT_EQ(resulting_bitrate(42000000, t), 250000u);
}

// 45 MHz (an F427 at 180 MHz) / 1 Mbit/s = 45: 3 x 15 gives 13/15 = 86.7 %, 5 x 9 gives
// 8/9 = 88.9 %: 15 quanta win (0.8 % from the target against 1.4 %).
TEST(BxcanTiming, OneMegabitFrom45MHzPicks15Quanta) {
    BxcanTiming t;
    ASSERT_TRUE(compute_bxcan_timing(45000000, 1000000, t));
    EXPECT_EQ(t.prescaler, 3u);
    EXPECT_EQ(t.bs1, 12u);
    EXPECT_EQ(t.bs2, 2u);
    EXPECT_EQ(resulting_bitrate(45000000, t), 1000000u);
}

TEST(BxcanTiming, EveryStandardRateFrom42MHzIsExactAndWithinLimits) {
    for (uint32_t rate : {1000000u, 500000u, 250000u, 125000u, 100000u, 50000u, 20000u, 10000u}) {
        BxcanTiming t;
        ASSERT_TRUE(compute_bxcan_timing(42000000, rate, t)) << rate;
        EXPECT_EQ(resulting_bitrate(42000000, t), rate);
        EXPECT_EQ(42000000u % (t.prescaler * t.quanta_per_bit()), 0u);
        EXPECT_GE(t.bs1, 1u);
        EXPECT_LE(t.bs1, 16u);
        EXPECT_GE(t.bs2, 1u);
        EXPECT_LE(t.bs2, 8u);
        EXPECT_LE(t.prescaler, 1024u);
        EXPECT_GE(t.sample_point_permille(), 750u) << rate;
        EXPECT_LE(t.sample_point_permille(), 900u) << rate;
    }
}

TEST(BxcanTiming, RefusesWhatTheClockCannotMakeExactly) {
    BxcanTiming t;
    t.prescaler = 99;
    EXPECT_FALSE(compute_bxcan_timing(42000000, 800000, t));   // 52.5 cycles a bit
    EXPECT_FALSE(compute_bxcan_timing(7000000, 1000000, t));   // only 7 cycles: too few quanta
    EXPECT_FALSE(compute_bxcan_timing(42000000, 2000000, t));  // above classic CAN
    EXPECT_FALSE(compute_bxcan_timing(42000000, 0, t));
    EXPECT_FALSE(compute_bxcan_timing(42000000, 5000, t));  // below 10 kbit/s
    EXPECT_EQ(t.prescaler, 99u) << "a refused computation must leave the output alone";
}

}  // namespace
