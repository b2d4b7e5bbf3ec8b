#include "firmware/modules/control/rate_controller.hpp"

#include <gtest/gtest.h>

// The D term damps: at the rate setpoint but accelerating (rates about to overshoot), the torque
// opposes the angular acceleration, kd * alpha of it (0.003 x 10 rad/s^2 = -0.03 on roll).
// Pushing with it instead would turn the damping into a growing oscillation.
TEST(RateController, DerivativeTermOpposesTheAngularAcceleration) {
    control::RateController c;
    c.configure(control::RateController::Config{});
    const Eigen::Vector3f rates(0.5f, -0.5f, 0.f);
    const Eigen::Vector3f torque = c.update(rates, rates, Eigen::Vector3f(10.f, -10.f, 0.f), 0.004f);
    EXPECT_NEAR(torque.x(), -0.03f, 1e-6f);
    EXPECT_NEAR(torque.y(), 0.03f, 1e-6f);
}
