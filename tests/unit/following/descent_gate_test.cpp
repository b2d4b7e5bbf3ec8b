#include <gtest/gtest.h>

#include "firmware/modules/following/descent_gate.hpp"

using following::DescentGate;
using Verdict = DescentGate::Verdict;

namespace {
DescentGate::Inputs over_bed(float height) {
    DescentGate::Inputs in;
    in.offset = Eigen::Vector2f(0.1f, -0.1f);
    in.relative_velocity = Eigen::Vector2f(0.1f, 0.f);
    in.var_horizontal_m2 = 0.1f;
    in.height_m = height;
    in.track_fresh = true;
    return in;
}
Verdict run(DescentGate& g, const DescentGate::Inputs& in, float seconds) {
    Verdict v = Verdict::Lost;
    for (int k = 0; k < static_cast<int>(seconds * 50.f + 0.5f); ++k) v = g.update(in, 0.02f);
    return v;
}
}  // namespace

// Inside: opens only after the dwell.
TEST(DescentGate, OpensAfterDwellInside) {
    DescentGate g;
    DescentGate::Config c;
    g.configure(c);
    EXPECT_EQ(run(g, over_bed(5.f), c.dwell_s - 0.1f), Verdict::Closed);
    EXPECT_EQ(run(g, over_bed(5.f), 0.2f), Verdict::Open);
}

// Outside by offset or by relative speed: closed, and a single sample outside restarts the dwell.
TEST(DescentGate, ClosedOutsideOffsetOrSpeed) {
    DescentGate g;
    DescentGate::Config c;
    g.configure(c);
    DescentGate::Inputs far = over_bed(5.f);
    far.offset = Eigen::Vector2f(1.2f, 0.f);
    EXPECT_EQ(run(g, far, 2.f), Verdict::Closed);
    EXPECT_NEAR(g.outside_for_s(), 2.f, 1e-3f);
    DescentGate::Inputs fast = over_bed(5.f);
    fast.relative_velocity = Eigen::Vector2f(0.f, 1.0f);
    EXPECT_EQ(run(g, fast, 2.f), Verdict::Closed);
    EXPECT_EQ(run(g, over_bed(5.f), 1.f), Verdict::Open);
    EXPECT_EQ(g.update(far, 0.02f), Verdict::Closed);
    EXPECT_EQ(g.update(over_bed(5.f), 0.02f), Verdict::Closed);  // the dwell starts again
}

// The allowed offset and speed narrow with the height: 0.6 m is inside at 6 m, outside at 1 m.
TEST(DescentGate, NarrowsWithHeight) {
    DescentGate g;
    DescentGate::Config c;
    g.configure(c);
    EXPECT_FLOAT_EQ(g.radius_at(10.f), c.radius_high_m);
    EXPECT_FLOAT_EQ(g.radius_at(0.2f), c.radius_low_m);
    EXPECT_NEAR(g.radius_at(3.5f), 0.5f * (c.radius_high_m + c.radius_low_m), 1e-5f);
    EXPECT_NEAR(g.speed_at(3.5f), 0.5f * (c.speed_high_m_s + c.speed_low_m_s), 1e-5f);
    DescentGate::Inputs in = over_bed(6.f);
    in.offset = Eigen::Vector2f(0.f, 0.6f);
    EXPECT_EQ(run(g, in, 1.f), Verdict::Open);
    in.height_m = 1.f;
    EXPECT_EQ(run(g, in, 1.f), Verdict::Closed);
}

// A stale track, or one not sure enough of the bed's position, is lost, wherever the vehicle is.
TEST(DescentGate, LostTrack) {
    DescentGate g;
    DescentGate::Config c;
    g.configure(c);
    DescentGate::Inputs in = over_bed(4.f);
    in.track_fresh = false;
    EXPECT_EQ(run(g, in, 1.f), Verdict::Lost);
    in = over_bed(4.f);
    in.var_horizontal_m2 = 2.f * c.var_max_m2;
    EXPECT_EQ(run(g, in, 1.f), Verdict::Lost);
    in.var_horizontal_m2 = NAN;
    EXPECT_EQ(g.update(in, 0.02f), Verdict::Lost);
}
