#include <gtest/gtest.h>

#include <cmath>

#include "firmware/core/angles.hpp"
#include "firmware/modules/detection/frames.hpp"
#include "firmware/modules/gimbal/gimbal_pointer.hpp"

namespace {
using core::kPi;  // a using-declaration, so the unity build may repeat it
constexpr float kHalfPi = kPi / 2;
const Eigen::Quaternionf kLevel = Eigen::Quaternionf::Identity();

// The angle between the camera axis (commanded angles, pitch clamped at -pi/2 as the gimbal does)
// and the direction to the target, for a level vehicle.
float miss(const gimbal::GimbalAngles& a, const Eigen::Vector3f& dir) {
    const Eigen::Vector3f axis = detection::camera_axis_body(std::fmax(-kHalfPi, a.pitch_rad), a.yaw_rad);
    return std::acos(std::fmin(1.f, axis.dot(dir.normalized())));
}
}  // namespace

TEST(GimbalPointer, TargetDirectlyBelowLooksStraightDownAndKeepsTheYaw) {
    gimbal::GimbalPointer p;
    p.reset(-0.5f, 0.3f);
    const gimbal::GimbalAngles a = p.update({0.f, 0.f, 5.f}, kLevel, 0.02f);
    EXPECT_NEAR(a.pitch_rad, -kHalfPi, 1e-6f);
    EXPECT_FLOAT_EQ(a.yaw_rad, 0.3f);
    EXPECT_FALSE(a.yaw_defined);
}

// The target 45 degrees off nadir, due east of the body (azimuth pi/2), the yaw at 0: the yaw
// slews at 2 rad/s, and the pitch is the one for the yaw reached, not for pi/2. After 0.1 s the
// yaw is 0.2 and the target lies along = 3 sin(0.2) = 0.59601 m ahead in that yaw's plane, 3 m
// below: pitch -atan2(3, 0.59601) = -(pi/2 - atan(0.59601 / 3)) = -1.37470.
TEST(GimbalPointer, PitchIsForTheYawTheGimbalHasOnItsWay) {
    gimbal::GimbalPointer p;
    p.reset(-0.5f, 0.f);
    const Eigen::Vector3f dir(0.f, 3.f, 3.f);
    gimbal::GimbalAngles a = p.update(dir, kLevel, 0.1f);
    EXPECT_NEAR(a.yaw_rad, 0.2f, 1e-6f);
    EXPECT_NEAR(a.pitch_rad, -1.37470f, 1e-4f);
    // 0.8 s more: the yaw reaches pi/2 and stays; the pitch is then -pi/4, on the target.
    for (int k = 0; k < 8; ++k) a = p.update(dir, kLevel, 0.1f);
    EXPECT_NEAR(a.yaw_rad, kHalfPi, 1e-6f);
    EXPECT_NEAR(a.pitch_rad, -kPi / 4, 1e-5f);
    EXPECT_LT(miss(a, dir), 1e-3f);
}

TEST(GimbalPointer, NearestYawStaysWithinTheRangeTheServoCanTurn) {
    // From 3.0 to -3.0: -3.0 + 2 pi = 3.2832 is past pi, so the long way round, through 0.
    EXPECT_FLOAT_EQ(gimbal::nearest_yaw(-3.f, 3.f, kPi), -3.f);
    // With room for it (a 3.3 rad range) the short way.
    EXPECT_NEAR(gimbal::nearest_yaw(-3.f, 3.f, 3.3f), -3.f + 2 * kPi, 1e-6f);
    // 3.5 is past pi; its turn 3.5 - 2 pi = -2.78319 is not.
    EXPECT_NEAR(gimbal::nearest_yaw(3.5f, 0.f, kPi), 3.5f - 2 * kPi, 1e-6f);
    // No turn fits in +-1: clamped.
    EXPECT_FLOAT_EQ(gimbal::nearest_yaw(2.f, 0.f, 1.f), 1.f);
}

// The bed passes under the vehicle, 3 m below, 0.3 m to the side, from 3 m ahead to 3 m behind at
// 1 m/s, one update every 20 ms, the gimbal where it was commanded (the pointer slews the yaw no
// faster than the servo). As the bed passes, its azimuth swings from 0.0997 to pi - 0.0997 within
// a second; the yaw cannot follow that at 2 rad/s. Whatever the yaw, the camera axis is never
// further from the bed than the bed is from nadir (tilted towards it in the yaw's plane, or
// straight down while it is behind that plane), so a bed inside the image when looking straight
// down (0.39 rad from the axis at HFOV 1 rad, 640 x 480) stays inside it; and at the end the
// yaw has come round to the bed's azimuth, atan2(0.3, -3) = 3.04192, and the axis is on it.
TEST(GimbalPointer, TargetPassingUnderStaysInView) {
    gimbal::GimbalPointer p;
    p.reset(-0.785f, 0.0997f);
    const float half_vfov = std::atan(std::tan(0.5f) * 480.f / 640.f);
    float worst_excess = -1.f;
    gimbal::GimbalAngles a;
    Eigen::Vector3f dir;
    for (int k = 0; k <= 450; ++k) {
        const float north = std::fmax(-3.f, 3.f - 0.02f * static_cast<float>(k));
        dir = Eigen::Vector3f(north, 0.3f, 3.f);
        a = p.update(dir, kLevel, 0.02f);
        const float off_nadir = std::atan2(std::hypot(dir.x(), dir.y()), dir.z());
        worst_excess = std::fmax(worst_excess, miss(a, dir) - off_nadir);
        if (off_nadir < half_vfov) {
            EXPECT_LT(miss(a, dir), half_vfov) << "step " << k;
        }
    }
    EXPECT_LE(worst_excess, 1e-4f);
    EXPECT_NEAR(a.yaw_rad, 3.04192f, 1e-4f);
    EXPECT_LT(miss(a, dir), 1e-3f);
}

TEST(GimbalPointer, NearestYawWithToleranceStaysAtTheStop) {
    // Wanted -3.0 from 3.0: its turn 3.2832 is 0.142 past pi, within a 0.35 tolerance: the stop,
    // pi, not the long way round to -3.0.
    EXPECT_FLOAT_EQ(gimbal::nearest_yaw(-3.f, 3.f, kPi, 0.35f), kPi);
    // 0.5 past the stop (wanted -pi + 0.5): beyond the tolerance, the long way it is.
    EXPECT_NEAR(gimbal::nearest_yaw(-kPi + 0.5f, 3.f, kPi, 0.35f), -kPi + 0.5f, 1e-6f);
    // Within range, the tolerance changes nothing.
    EXPECT_FLOAT_EQ(gimbal::nearest_yaw(1.f, 0.f, kPi, 0.35f), 1.f);
}

// The bed behind a level vehicle, 0.45 rad off nadir (5 m below, 2.41 m out), its bearing
// drifting across the tail from 3.0 to -2.9 rad (through pi) in 1 s, the gimbal's yaw at the
// first bearing. Without the tolerance the yaw wants -2.9's only turn in range and turns the long
// way round (5.9 rad at 2 rad/s), straight down while the bed is behind its plane: the camera
// misses the bed by its 0.45 rad from nadir, outside the image's 0.39 rad half height. With it
// the yaw waits at the stop, pi, and the bed stays aside of the camera's plane by at most
// asin(sin(0.45) sin(0.24)) = 0.104 rad and on the axis along it: a miss of at most 0.104 rad.
TEST(GimbalPointer, BearingAcrossTheTailStaysInViewFromTheStop) {
    const float half_vfov = std::atan(std::tan(0.5f) * 480.f / 640.f);
    const float e = 0.45f;
    for (float tol : {0.f, 0.35f}) {
        gimbal::GimbalPointer p;
        gimbal::GimbalPointer::Config c;
        c.wrap_tolerance_rad = tol;
        p.configure(c);
        p.reset(-kHalfPi + e, 3.f);
        float worst = 0.f;
        for (int k = 0; k <= 100; ++k) {
            float bearing = 3.f + (2.f * kPi - 5.9f) * 0.01f * static_cast<float>(k);  // 3.0 .. 3.3832
            if (bearing > kPi) bearing -= 2.f * kPi;
            const Eigen::Vector3f dir(std::sin(e) * std::cos(bearing), std::sin(e) * std::sin(bearing), std::cos(e));
            const gimbal::GimbalAngles a = p.update(dir, kLevel, 0.01f);
            worst = std::fmax(worst, miss(a, dir));
        }
        if (tol == 0.f) {
            EXPECT_GT(worst, half_vfov);
        } else {
            EXPECT_NEAR(worst, std::asin(std::sin(e) * std::sin(3.3832f - kPi)), 2e-3f);
            EXPECT_LT(worst, half_vfov);
        }
    }
}

// lead_yaw: the bearing less the heading, tilt left out. Vehicle heading pi/2 (east), rolled
// 0.2 rad: a lead 3 m north, 6 m below is at bearing 0, so yaw -pi/2; a lead 0.1 m off the
// vertical 6 m below (0.017 rad, under the 0.02 minimum) has no bearing worth turning to.
TEST(GimbalPointer, LeadYawIsTheBearingFromTheHeading) {
    const Eigen::Quaternionf q = Eigen::Quaternionf(Eigen::AngleAxisf(kHalfPi, Eigen::Vector3f::UnitZ())) *
                                 Eigen::Quaternionf(Eigen::AngleAxisf(0.2f, Eigen::Vector3f::UnitX()));
    EXPECT_NEAR(gimbal::lead_yaw({3.f, 0.f, 6.f}, q, 0.02f), -kHalfPi, 1e-5f);
    EXPECT_TRUE(std::isnan(gimbal::lead_yaw({0.1f, 0.f, 6.f}, q, 0.02f)));
    EXPECT_TRUE(std::isnan(gimbal::lead_yaw(Eigen::Vector3f::Constant(NAN), q, 0.02f)));
}

// Arriving: the bed passes under a level vehicle 6 m below, 0.3 m east, from 3 m ahead to 6 m
// behind at 1 m/s. Held near nadir (the old way), the yaw still points ahead as the bed passes
// under; released only 0.15 rad off (0.9 m behind), it has nearly half a circle to turn at
// 2 rad/s, while the bed, behind its plane, goes on past the straight-down image's edge
// (0.39 rad, 2.46 m behind): the miss exceeds the half height. With the lead (the bed 0.5 s on,
// at the relative velocity) the yaw turns while the bed is still near nadir and is round before
// the bed gets to the edge: the camera's miss stays inside the half height.
TEST(GimbalPointer, LeadTurnsTheYawBeforeTheBedPassesUnder) {
    const float half_vfov = std::atan(std::tan(0.5f) * 480.f / 640.f);
    for (bool lead : {false, true}) {
        gimbal::GimbalPointer p;
        p.reset(-1.1f, 0.f);
        float worst = 0.f;
        for (int k = 0; k <= 450; ++k) {
            const float north = 3.f - 0.02f * static_cast<float>(k);
            const Eigen::Vector3f dir(north, 0.3f, 6.f);
            const Eigen::Vector3f ahead = lead ? Eigen::Vector3f(north - 0.5f, 0.3f, 6.f) : Eigen::Vector3f::Constant(NAN);
            const gimbal::GimbalAngles a = p.update(dir, kLevel, 0.02f, ahead);
            worst = std::fmax(worst, miss(a, dir));
        }
        if (lead) {
            EXPECT_LT(worst, half_vfov);
        } else {
            EXPECT_GT(worst, half_vfov);
        }
        RecordProperty(lead ? "worst_with_lead" : "worst_held", std::to_string(worst));
    }
}
