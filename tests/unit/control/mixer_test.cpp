#include <gtest/gtest.h>

#include <random>

#include "firmware/modules/control/mixer.hpp"

using control::QuadXMixer;

TEST(Mixer, HoverIsEqualThrottle) {
    QuadXMixer mixer;
    const QuadXMixer::Result r = mixer.mix(Eigen::Vector3f::Zero(), 0.5f);
    for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(r.throttle(i), 0.5f);
    EXPECT_FALSE(r.saturated);
}

// Signs from the motor layout: roll right speeds up the left motors (2, 3), pitch up the front
// ones (1, 3), yaw right the counter-clockwise ones (1, 2).
TEST(Mixer, TorqueSignsFollowQuadXLayout) {
    QuadXMixer mixer;
    Eigen::Vector4f t = mixer.mix(Eigen::Vector3f(0.2f, 0.f, 0.f), 0.5f).throttle;
    EXPECT_GT(t(1), t(0));
    EXPECT_GT(t(2), t(3));
    t = mixer.mix(Eigen::Vector3f(0.f, 0.2f, 0.f), 0.5f).throttle;
    EXPECT_GT(t(0), t(1));
    EXPECT_GT(t(2), t(3));
    t = mixer.mix(Eigen::Vector3f(0.f, 0.f, 0.2f), 0.5f).throttle;
    EXPECT_GT(t(0), t(2));
    EXPECT_GT(t(1), t(3));
}

// Mixer inverse: unmix(mix(c)) == c wherever nothing saturates.
TEST(Mixer, InverseRecoversControls) {
    QuadXMixer mixer;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> torque(-0.6f, 0.6f), thrust(0.35f, 0.65f);
    int checked = 0;
    for (int i = 0; i < 1000; ++i) {
        const Eigen::Vector3f tq(torque(rng), torque(rng), torque(rng));
        const float th = thrust(rng);
        const QuadXMixer::Result r = mixer.mix(tq, th);
        if (r.saturated) continue;
        ++checked;
        const Eigen::Vector4f back = mixer.unmix(r.throttle);
        EXPECT_NEAR(back(0), tq.x(), 1e-5f);
        EXPECT_NEAR(back(1), tq.y(), 1e-5f);
        EXPECT_NEAR(back(2), tq.z(), 1e-5f);
        EXPECT_NEAR(back(3), th, 1e-5f);
    }
    EXPECT_GT(checked, 300);
}

// Attitude wins over thrust: at full thrust a roll command is kept whole and the collective gives
// way; with too much yaw the roll/pitch part is still whole and yaw is cut.
TEST(Mixer, SaturationKeepsAttitudeOverThrust) {
    QuadXMixer mixer;
    QuadXMixer::Result r = mixer.mix(Eigen::Vector3f(0.8f, 0.f, 0.f), 1.f);
    EXPECT_TRUE(r.saturated);
    Eigen::Vector4f back = mixer.unmix(r.throttle);
    EXPECT_NEAR(back(0), 0.8f, 1e-5f);
    EXPECT_LT(back(3), 1.f);
    EXPECT_LE(r.throttle.maxCoeff(), 1.f);
    EXPECT_GE(r.throttle.minCoeff(), 0.f);

    // A stronger mixer so that yaw alone overflows: roll/pitch spread 0.9 fits, yaw must give way.
    QuadXMixer strong(0.5f);
    r = strong.mix(Eigen::Vector3f(0.6f, 0.3f, 1.f), 0.5f);
    back = strong.unmix(r.throttle);
    EXPECT_TRUE(r.saturated);
    EXPECT_NEAR(back(0), 0.6f, 1e-4f);
    EXPECT_NEAR(back(1), 0.3f, 1e-4f);
    EXPECT_LT(back(2), 0.9f);
    EXPECT_GT(back(2), 0.f);
    EXPECT_LE(r.throttle.maxCoeff(), 1.f + 1e-6f);
    EXPECT_GE(r.throttle.minCoeff(), -1e-6f);

    // Near zero thrust the collective rises so the torque can still be produced.
    r = mixer.mix(Eigen::Vector3f(0.f, 0.4f, 0.f), 0.f);
    EXPECT_NEAR(mixer.unmix(r.throttle)(1), 0.4f, 1e-5f);
}
