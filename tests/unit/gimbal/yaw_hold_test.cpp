#include <gtest/gtest.h>

#include <cmath>

#include "firmware/core/angles.hpp"
#include "firmware/modules/detection/frames.hpp"
#include "firmware/modules/gimbal/pointing.hpp"
#include "firmware/modules/gimbal/yaw_hold.hpp"

namespace {
using core::kPi;  // a using-declaration, so the unity build may repeat it
constexpr float kRightAngle = kPi / 2;
// Vertical half field of view of the course camera: atan(tan(0.5) * 480 / 640).
const float kHalfVfov = std::atan(std::tan(0.5f) * 480.f / 640.f);

// The camera axis in NED for commanded angles, pitch clamped at -pi/2 as the gimbal does.
Eigen::Vector3f axis_ned(const Eigen::Quaternionf& q, const gimbal::GimbalAngles& a) {
    return q * detection::camera_axis_body(std::fmax(-kRightAngle, a.pitch_rad), a.yaw_rad);
}
}  // namespace

// A truck 5 m below drives straight under the vehicle along north. Without the hold, point_at's
// yaw jumps from 0 to pi at the crossing (the servo needs 1.5 s for that at 2 rad/s); with it,
// the yaw stays put and the camera axis never misses the truck by more than the half field of view.
TEST(YawHold, TargetPassingUnderDoesNotFlipYaw) {
    const Eigen::Quaternionf level = Eigen::Quaternionf::Identity();
    gimbal::YawHold hold;
    float yaw = 0.f;
    float worst_miss = 0.f;
    float direct_first = 0.f, direct_last = 0.f;
    for (int i = 0; i <= 100; ++i) {
        const float north = 1.6f - 0.032f * static_cast<float>(i);  // 1.6 m ahead to 1.6 m behind
        const Eigen::Vector3f dir(north, 0.05f, 5.f);
        const gimbal::GimbalAngles direct = gimbal::point_at(dir, level, yaw);
        if (i == 0) direct_first = direct.yaw_rad;
        direct_last = direct.yaw_rad;
        const gimbal::GimbalAngles a = hold.choose(dir, level, direct, yaw);
        // Ahead the direct yaw is atan(0.05 / north), under 0.04 rad; then it is held.
        EXPECT_LT(std::fabs(a.yaw_rad), 0.04f) << "step " << i;
        yaw = a.yaw_rad;
        const Eigen::Vector3f axis = axis_ned(level, a);
        const float miss = std::acos(std::fmin(1.f, axis.dot(dir.normalized())));
        worst_miss = std::fmax(worst_miss, miss);
    }
    // The direct solution does flip (the case the hold is for)...
    EXPECT_NEAR(std::fabs(direct_last - direct_first), kPi - 2.f * std::atan(0.05f / 1.6f), 1e-4f);
    // ...while the held camera keeps the truck in the image all along: behind the vehicle it
    // looks straight down and misses by the off-nadir angle, atan(1.6 / 5) at most.
    EXPECT_LE(worst_miss, std::atan(std::hypot(1.6f, 0.05f) / 5.f) + 1e-4f);
    EXPECT_LT(worst_miss, kHalfVfov);
}

// In the hold, a target in front of the held yaw plane is hit exactly by tilting the pitch.
TEST(YawHold, PitchTiltsTowardsTargetInHeldPlane) {
    const Eigen::Quaternionf q(Eigen::AngleAxisf(0.7f, Eigen::Vector3f::UnitZ()) *
                               Eigen::AngleAxisf(0.1f, Eigen::Vector3f::UnitX()));
    gimbal::YawHold hold;
    const float held_yaw = 0.4f;
    // Target in the body plane at azimuth held_yaw, 0.2 rad off the body z axis, 6 m away.
    const Eigen::Vector3f body_dir(std::sin(0.2f) * std::cos(held_yaw), std::sin(0.2f) * std::sin(held_yaw),
                                   std::cos(0.2f));
    const Eigen::Vector3f dir = q * (6.f * body_dir);
    const gimbal::GimbalAngles a = hold.choose(dir, q, gimbal::point_at(dir, q, held_yaw), held_yaw);
    EXPECT_TRUE(hold.holding());
    EXPECT_FLOAT_EQ(a.yaw_rad, held_yaw);
    EXPECT_NEAR(a.pitch_rad, -kRightAngle + 0.2f, 1e-5f);
    EXPECT_GT(axis_ned(q, a).dot(dir.normalized()), 0.99999f);
}

// Far from nadir the direct solution is used, and the hold has hysteresis.
TEST(YawHold, ReleasesFarFromNadirWithHysteresis) {
    const Eigen::Quaternionf level = Eigen::Quaternionf::Identity();
    gimbal::YawHold hold;
    auto at = [&](float off_nadir, float azimuth) {
        const Eigen::Vector3f dir(std::sin(off_nadir) * std::cos(azimuth), std::sin(off_nadir) * std::sin(azimuth),
                                  std::cos(off_nadir));
        return hold.choose(dir, level, gimbal::point_at(dir, level, 0.f), 0.f);
    };
    gimbal::GimbalAngles a = at(0.6f, 2.f);  // well off nadir: direct
    EXPECT_FALSE(hold.holding());
    EXPECT_NEAR(a.yaw_rad, 2.f, 1e-5f);
    EXPECT_NEAR(a.pitch_rad, -kRightAngle + 0.6f, 1e-5f);
    a = at(0.3f, 2.f);  // between hold and release, not yet holding: direct
    EXPECT_FALSE(hold.holding());
    a = at(0.1f, 2.f);  // near nadir: hold
    EXPECT_TRUE(hold.holding());
    EXPECT_FLOAT_EQ(a.yaw_rad, 0.f);
    a = at(0.3f, 2.f);  // still inside release: keeps holding
    EXPECT_TRUE(hold.holding());
    a = at(0.4f, 2.f);  // beyond release
    EXPECT_FALSE(hold.holding());
    EXPECT_NEAR(a.yaw_rad, 2.f, 1e-5f);
}
