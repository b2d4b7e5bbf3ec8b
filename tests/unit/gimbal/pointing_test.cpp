#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "firmware/core/angles.hpp"
#include "firmware/modules/detection/frames.hpp"
#include "firmware/modules/gimbal/pointing.hpp"

namespace {
using core::kPi;  // a using-declaration, so the unity build may repeat it
}

TEST(GimbalPointing, LevelVehicleKnownCases) {
    const Eigen::Quaternionf level = Eigen::Quaternionf::Identity();
    gimbal::GimbalAngles a = gimbal::point_at(Eigen::Vector3f(10.f, 0.f, 0.f), level, 0.f);
    EXPECT_NEAR(a.pitch_rad, 0.f, 1e-6f);
    EXPECT_NEAR(a.yaw_rad, 0.f, 1e-6f);
    // East and 45 degrees below: yaw +90 degrees, pitch -45 degrees.
    a = gimbal::point_at(Eigen::Vector3f(0.f, 5.f, 5.f), level, 0.f);
    EXPECT_NEAR(a.pitch_rad, -kPi / 4, 1e-6f);
    EXPECT_NEAR(a.yaw_rad, kPi / 2, 1e-6f);
    // Behind and slightly left.
    a = gimbal::point_at(Eigen::Vector3f(-10.f, -0.1f, 0.f), level, 0.f);
    EXPECT_NEAR(std::fabs(a.yaw_rad), kPi, 0.02f);
    // Straight down: pitch -90 degrees, yaw undefined so the previous one is kept.
    a = gimbal::point_at(Eigen::Vector3f(0.f, 0.f, 3.f), level, 0.25f);
    EXPECT_NEAR(a.pitch_rad, -kPi / 2, 1e-6f);
    EXPECT_FALSE(a.yaw_defined);
    EXPECT_FLOAT_EQ(a.yaw_rad, 0.25f);
}

// For random attitudes and targets, the camera axis built from the commanded angles (the same
// gimbal kinematics the detector inverts) points at the target.
TEST(GimbalPointing, RandomAttitudesCameraAxisHitsTarget) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> angle(-kPi, kPi), tilt(-0.8f, 0.8f), pos(-60.f, 60.f);
    for (int i = 0; i < 2000; ++i) {
        const Eigen::Quaternionf q(Eigen::AngleAxisf(angle(rng), Eigen::Vector3f::UnitZ()) *
                                   Eigen::AngleAxisf(tilt(rng), Eigen::Vector3f::UnitY()) *
                                   Eigen::AngleAxisf(tilt(rng), Eigen::Vector3f::UnitX()));
        const Eigen::Vector3f vehicle(pos(rng), pos(rng), -10.f - std::fabs(pos(rng)) * 0.3f);
        const Eigen::Vector3f target(pos(rng), pos(rng), pos(rng) * 0.2f);
        const Eigen::Vector3f t = target - vehicle;
        const gimbal::GimbalAngles a = gimbal::point_at(t, q, 0.f);
        ASSERT_TRUE(a.yaw_defined);
        EXPECT_GE(a.pitch_rad, -kPi / 2 - 1e-5f);
        EXPECT_LE(a.pitch_rad, kPi / 2 + 1e-5f);
        const Eigen::Vector3f axis_ned = q * detection::camera_axis_body(a.pitch_rad, a.yaw_rad);
        const float miss = std::atan2(axis_ned.cross(t).norm(), axis_ned.dot(t));
        EXPECT_LT(miss, 1e-3f) << "case " << i;
    }
}
