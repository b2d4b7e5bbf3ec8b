#include "firmware/modules/land_detector/land_detector.hpp"

#include <gtest/gtest.h>

namespace {

using LD = land_detector::LandDetector;

LD::Input sample(uint64_t t_us, float thrust, float vz, float az = 0.f) {
    LD::Input in;
    in.timestamp_us = t_us;
    in.armed = true;
    in.thrust = thrust;
    in.vertical_velocity_m_s = vz;
    in.acceleration_m_s2[2] = az;
    return in;
}

}  // namespace

TEST(LandDetector, LandedAfterTheTriggerTimeOfQuiet) {
    LD ld;
    LD::Output out;
    uint64_t t = 0;
    for (; t < 2000000; t += 4000) out = ld.update(sample(t, 0.5f, -0.8f));  // descending at hover thrust
    EXPECT_FALSE(out.maybe_landed);
    uint64_t touchdown = t;
    for (; t < touchdown + 700000; t += 4000) out = ld.update(sample(t, 0.2f, 0.f));
    EXPECT_TRUE(out.maybe_landed);
    EXPECT_FALSE(out.landed);  // 0.7 s < 0.8 s
    for (; t < touchdown + 900000; t += 4000) out = ld.update(sample(t, 0.2f, 0.f));
    EXPECT_TRUE(out.landed);
}

TEST(LandDetector, HoverIsNotLanded) {
    LD ld;
    LD::Output out;
    for (uint64_t t = 0; t < 5000000; t += 4000) out = ld.update(sample(t, 0.5f, 0.02f));
    EXPECT_FALSE(out.maybe_landed);
}

TEST(LandDetector, AnyViolationRestartsTheClock) {
    LD ld;
    LD::Output out;
    uint64_t t = 0;
    for (; t < 600000; t += 4000) out = ld.update(sample(t, 0.2f, 0.f));
    out = ld.update(sample(t, 0.2f, 0.5f));  // a bounce
    EXPECT_FALSE(out.maybe_landed);
    t += 4000;
    uint64_t restart = t;
    for (; t < restart + 600000; t += 4000) out = ld.update(sample(t, 0.2f, 0.f));
    EXPECT_FALSE(out.landed);
}

TEST(LandDetector, JoltInAccelerationIsNotQuiet) {
    LD ld;
    LD::Output out;
    uint64_t t = 0;
    for (; t < 400000; t += 4000) out = ld.update(sample(t, 0.2f, 0.f, 0.f));
    out = ld.update(sample(t, 0.2f, 0.f, 6.f));  // an impact
    EXPECT_FALSE(out.maybe_landed);
}

TEST(LandDetector, DisarmedIsLanded) {
    LD ld;
    LD::Input in = sample(0, 0.f, 0.f);
    in.armed = false;
    EXPECT_TRUE(ld.update(in).landed);
}
