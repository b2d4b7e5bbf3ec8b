#include <gtest/gtest.h>

#include "firmware/modules/land_detector/land_logic.hpp"

using land_detector::LandLogic;

namespace {
LandLogic::Inputs at(uint64_t t_ms, bool armed, float thrust, float vz, float az) {
    LandLogic::Inputs in;
    in.now_us = t_ms * 1000u;
    in.armed = armed;
    in.thrust = thrust;
    in.vertical_speed = vz;
    in.vertical_accel = az;
    return in;
}
}  // namespace

TEST(LandLogic, DisarmedIsLanded) {
    LandLogic l;
    l.update(at(0, false, 0.f, 0.f, 0.f));
    EXPECT_TRUE(l.landed());
}

TEST(LandLogic, AirborneOnTakeoffLandedAfterTriggerTime) {
    LandLogic l;
    l.configure(LandLogic::Config{});
    l.update(at(0, true, 0.6f, -0.5f, -2.f));  // climbing out
    EXPECT_FALSE(l.landed());
    l.update(at(100, true, 0.5f, 0.f, 0.f));  // hovering: hover thrust is not low
    EXPECT_FALSE(l.landed());
    // Touchdown: the velocity loop winds the thrust down, no vertical motion.
    l.update(at(1000, true, 0.2f, 0.05f, 0.1f));
    EXPECT_FALSE(l.maybe_landed());
    l.update(at(1400, true, 0.2f, 0.02f, 0.1f));
    EXPECT_TRUE(l.maybe_landed());
    EXPECT_FALSE(l.landed());
    l.update(at(2000, true, 0.2f, 0.02f, 0.1f));
    EXPECT_TRUE(l.landed());
    // A bounce (vertical speed) resets it at once.
    l.update(at(2100, true, 0.2f, 0.6f, 0.1f));
    EXPECT_FALSE(l.landed());
    EXPECT_FALSE(l.maybe_landed());
}

// A slow descent at low thrust is not a landing: the vertical speed says it still moves.
TEST(LandLogic, DescentIsNotLanding) {
    LandLogic l;
    l.configure(LandLogic::Config{});
    for (uint64_t t = 0; t < 5000; t += 20) {
        l.update(at(t, true, 0.25f, 0.5f, 0.f));
        ASSERT_FALSE(l.landed());
    }
    // Nor is a jolt of vertical acceleration with low thrust and no speed.
    for (uint64_t t = 5000; t < 8000; t += 20) {
        l.update(at(t, true, 0.25f, 0.f, 3.f));
        ASSERT_FALSE(l.landed());
    }
}

// Descending blind (the estimator's vertical speed is noise), tipped on the ground with the
// attitude loop still pushing: thrust 0.35 and a vertical speed swinging by 2 m/s never look
// quiet, but the sonar reading the ground under the skids does, for the trigger time.
TEST(LandLogic, TheGroundUnderTheSkidsIsALandingWithoutANavigationSolution) {
    LandLogic l;
    l.configure(LandLogic::Config{});
    for (uint64_t t = 0; t < 5000; t += 20) {
        const float vz = (t / 200) % 2 == 0 ? 2.f : -2.f;
        l.update(at(t, true, 0.35f, vz, 0.5f));
        ASSERT_FALSE(l.landed());
    }
    for (uint64_t t = 5000; t < 5980; t += 20) {
        LandLogic::Inputs in = at(t, true, 0.35f, 2.f, 0.5f);
        in.ground_seen = true;
        l.update(in);
        ASSERT_FALSE(l.landed()) << t;
    }
    LandLogic::Inputs in = at(6000, true, 0.35f, -2.f, 0.5f);
    in.ground_seen = true;
    l.update(in);
    EXPECT_TRUE(l.landed());
}
