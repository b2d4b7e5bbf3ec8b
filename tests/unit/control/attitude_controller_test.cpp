#include "firmware/modules/control/attitude_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

// q and -q are the same attitude. A setpoint 3 rad (172 degrees) to the left, handed over as
// either sign of its quaternion, is reached turning left by 3 rad, never right by 3.28 rad: the
// commanded yaw rate is positive and kp * 2 sin(1.5) either way.
TEST(AttitudeController, TakesTheShortestWayRoundWhateverTheQuaternionSign) {
    control::AttitudeController c;
    c.set_gains(Eigen::Vector3f::Constant(1.f));
    c.set_rate_limits(Eigen::Vector3f::Constant(100.f));
    const Eigen::Quaternionf q = Eigen::Quaternionf::Identity();
    const Eigen::Quaternionf sp(Eigen::AngleAxisf(3.f, Eigen::Vector3f::UnitZ()));
    Eigen::Quaternionf sp_negated = sp;
    sp_negated.coeffs() = -sp.coeffs();
    for (const Eigen::Quaternionf& s : {sp, sp_negated}) {
        const Eigen::Vector3f rates = c.update(q, s);
        EXPECT_NEAR(rates.z(), 2.f * std::sin(1.5f), 1e-5f);
        EXPECT_NEAR(rates.x(), 0.f, 1e-6f);
        EXPECT_NEAR(rates.y(), 0.f, 1e-6f);
    }
}
