#include "firmware/modules/control/range_rate.hpp"

#include <gtest/gtest.h>

#include <cmath>

using control::RangeRate;

namespace {
constexpr uint64_t kPeriodUs = 50000;  // the sonar's 20 Hz
}

TEST(RangeRate, ARampGivesItsSlopeAndNoRateBeforeTwoReadings) {
    RangeRate r;
    r.update(1000000, 4.0f, true);
    EXPECT_FALSE(r.fresh(1000000));
    for (int k = 1; k <= 40; ++k) r.update(1000000 + k * kPeriodUs, 4.0f - 0.05f * static_cast<float>(k), true);
    ASSERT_TRUE(r.fresh(1000000 + 40 * kPeriodUs));
    EXPECT_NEAR(r.rate_m_s(), -1.0f, 1e-3f);  // 5 cm every 50 ms, coming down
}

TEST(RangeRate, AnEdgeRestartsTheRateInsteadOfASpike) {
    RangeRate r;
    uint64_t t = 1000000;
    for (int k = 0; k < 10; ++k, t += kPeriodUs) r.update(t, 3.0f - 0.025f * static_cast<float>(k), true);
    r.update(t, 2.0f, true);  // a 1 m platform slides under
    EXPECT_FALSE(r.fresh(t));
    t += kPeriodUs;
    r.update(t, 1.975f, true);
    ASSERT_TRUE(r.fresh(t));
    EXPECT_NEAR(r.rate_m_s(), -0.5f, 1e-3f);  // the first difference after the edge, not -20 m/s
}

TEST(RangeRate, InvalidOrStaleReadingsLeaveNoRate) {
    RangeRate r;
    r.update(1000000, 2.0f, true);
    r.update(1050000, 1.95f, true);
    ASSERT_TRUE(r.fresh(1050000));
    EXPECT_FALSE(r.fresh(1050000 + RangeRate::kStaleUs + 1));
    r.update(1100000, NAN, true);
    EXPECT_FALSE(r.fresh(1100000));
    r.update(1150000, 1.9f, false);  // out of range: no echo
    EXPECT_FALSE(r.fresh(1150000));
    r.update(1200000, 1.85f, true);  // one reading again: no rate until the next
    EXPECT_FALSE(r.fresh(1200000));
    r.update(1200000, 1.85f, true);  // the same reading read twice changes nothing
    EXPECT_FALSE(r.fresh(1200000));
}
