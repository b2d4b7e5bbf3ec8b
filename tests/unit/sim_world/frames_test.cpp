#include "sim_host/world/frames.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace {

using sim::Mat3;
using sim::Vec3;

void expect_vec_near(const Vec3& a, const Vec3& b, double tol = 1e-12) {
    EXPECT_NEAR(a.x(), b.x(), tol);
    EXPECT_NEAR(a.y(), b.y(), tol);
    EXPECT_NEAR(a.z(), b.z(), tol);
}

TEST(SimFrames, NedEnuByHand) {
    // 1 m north, 2 m east, 3 m down is 2 m east, 1 m north, 3 m below in ENU.
    expect_vec_near(sim::ned_to_enu(Vec3(1, 2, 3)), Vec3(2, 1, -3));
    expect_vec_near(sim::enu_to_ned(sim::ned_to_enu(Vec3(1, 2, 3))), Vec3(1, 2, 3));
    expect_vec_near(sim::frd_to_flu(Vec3(1, 2, 3)), Vec3(1, -2, -3));
}

TEST(SimFrames, YawNorthInNedIsYawEastQuarterTurnInEnu) {
    // A level vehicle pointing north: NED attitude identity. In ODE (ENU/FLU) its forward axis
    // is world y (north) and its left axis is world -x (west).
    const Mat3 r_enu_flu = sim::enu_flu_from_ned_frd(Mat3::Identity());
    expect_vec_near(r_enu_flu * Vec3::UnitX(), Vec3(0, 1, 0));
    expect_vec_near(r_enu_flu * Vec3::UnitY(), Vec3(-1, 0, 0));
    expect_vec_near(r_enu_flu * Vec3::UnitZ(), Vec3(0, 0, 1));
    EXPECT_NEAR(r_enu_flu.determinant(), 1.0, 1e-12);
}

TEST(SimFrames, AttitudeRoundTripAndVectorConsistency) {
    const Mat3 r = sim::rotation_from_euler(0.3, -0.2, 2.5);
    const Mat3 back = sim::ned_frd_from_enu_flu(sim::enu_flu_from_ned_frd(r));
    EXPECT_TRUE(back.isApprox(r, 1e-12));
    // A body vector rotated in NED equals the same vector rotated in ENU, converted.
    const Vec3 v_frd(0.4, -1.2, 2.0);
    const Vec3 via_ned = r * v_frd;
    const Vec3 via_enu =
        sim::enu_to_ned(sim::enu_flu_from_ned_frd(r) * sim::frd_to_flu(v_frd));
    expect_vec_near(via_ned, via_enu);
}

TEST(SimFrames, EulerMatchesHandRotation) {
    // Yaw 90 deg: body forward points east.
    expect_vec_near(sim::rotation_from_euler(0, 0, M_PI / 2) * Vec3::UnitX(), Vec3(0, 1, 0));
    // Pitch +90 deg (nose up): body forward points up, i.e. -z in NED.
    expect_vec_near(sim::rotation_from_euler(0, M_PI / 2, 0) * Vec3::UnitX(), Vec3(0, 0, -1));
}

TEST(SimFrames, OdeRotationLayout) {
    const Mat3 r = sim::rotation_from_euler(0.1, 0.2, 0.3);
    dMatrix3 ode;
    sim::to_ode_rotation(r, ode);
    EXPECT_TRUE(sim::from_ode_rotation(ode).isApprox(r, 1e-15));
    EXPECT_EQ(ode[1], r(0, 1));  // row-major, 4 columns
    EXPECT_EQ(ode[4], r(1, 0));
}

TEST(SimFrames, YawOnlyOdeRotationIsTheGeneralPathsToTheBit) {
    // The truck's shortcut against the general conversion it replaces, over every quadrant and
    // the wrap (== on doubles: the same value, a zero's sign aside).
    for (int k = -400; k <= 400; ++k) {
        const double yaw = k * 0.0173;
        dMatrix3 general;
        sim::to_ode_rotation(sim::enu_flu_from_ned_frd(sim::rotation_from_euler(0, 0, yaw)), general);
        const std::array<dReal, 12> fast = sim::ode_rotation_of_yaw(yaw);
        for (int i = 0; i < 12; ++i) EXPECT_EQ(fast[i], general[i]) << "yaw " << yaw << " entry " << i;
    }
    // And by hand: heading east (yaw 90 deg), the body's forward axis is ENU x.
    const std::array<dReal, 12> east = sim::ode_rotation_of_yaw(M_PI / 2);
    EXPECT_NEAR(east[0], 1.0, 1e-15);  // row 0, column 0: forward's east component
    EXPECT_NEAR(east[4], 0.0, 1e-15);
}

}  // namespace
