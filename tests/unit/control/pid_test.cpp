#include "firmware/modules/control/pid.hpp"

#include <gtest/gtest.h>

// Anti-windup: held in saturation by a large error for 10 s, the integrator does not charge up,
// so when the error reverses the output follows at once (-0.5, the P term) instead of staying
// saturated until a wound-up integrator (up to its limit of 10) has run down.
TEST(Pid3, IntegratorDoesNotWindUpInSaturation) {
    control::Pid3 pid;
    control::Pid3::Gains g;
    g.kp = Eigen::Vector3f::Constant(1.f);
    g.ki = Eigen::Vector3f::Constant(1.f);
    g.integrator_limit = Eigen::Vector3f::Constant(10.f);
    g.output_limit = Eigen::Vector3f::Constant(1.f);
    pid.set_gains(g);
    const Eigen::Vector3f zero = Eigen::Vector3f::Zero();
    for (int k = 0; k < 1000; ++k) EXPECT_FLOAT_EQ(pid.update(Eigen::Vector3f::Constant(5.f), zero, 0.01f).x(), 1.f);
    EXPECT_FLOAT_EQ(pid.integrator().x(), 0.f);
    const Eigen::Vector3f out = pid.update(Eigen::Vector3f::Constant(-0.5f), zero, 0.01f);
    EXPECT_NEAR(out.x(), -0.5f, 1e-6f);  // P alone: the integrator's first step counts from the next run
}
