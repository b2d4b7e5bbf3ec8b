#include <gtest/gtest.h>

#include <cmath>

#include "firmware/modules/following/intercept_guidance.hpp"

using following::InterceptGuidance;

// Close in: the setpoint is the target and the feed-forward its velocity (the position
// controller's gain closes the rest).
TEST(InterceptGuidance, CloseInAimsAtTheTarget) {
    InterceptGuidance g;
    g.configure(InterceptGuidance::Config{});
    const Eigen::Vector2f target(10.f, 20.f), vt(0.f, 6.f);
    const InterceptGuidance::Outputs out = g.update(Eigen::Vector2f(10.3f, 19.8f), target, vt, 0.f);
    EXPECT_NEAR((out.setpoint - target).norm(), 0.f, 1e-5f);
    EXPECT_NEAR((out.velocity_ff - vt).norm(), 0.f, 1e-6f);
}

// Far out: the correction (the command minus the target's velocity) points at the target, so the
// relative motion is along the line of sight (a collision course), and its size is what the
// vehicle can brake from and what its speed limit leaves over the target's speed.
TEST(InterceptGuidance, FarOutClosesAlongTheLineOfSightWithinLimits) {
    InterceptGuidance::Config c;
    InterceptGuidance g;
    g.configure(c);
    const Eigen::Vector2f vehicle(0.f, 0.f), target(-40.f, 30.f), vt(0.f, 6.f);
    InterceptGuidance::Outputs out;
    for (int k = 0; k < 200; ++k) out = g.update(vehicle, target, vt, 0.02f);  // acceleration ramp done
    const Eigen::Vector2f correction = c.position_gain_1_s * (out.setpoint - vehicle);
    EXPECT_NEAR(correction.normalized().dot((target - vehicle).normalized()), 1.f, 1e-5f);
    EXPECT_NEAR(correction.norm(), std::fmin(std::sqrt(2.f * c.max_accel_m_s2 * 50.f), c.max_speed_m_s - 6.f), 1e-3f);
    EXPECT_NEAR((out.velocity_ff - vt).norm(), 0.f, 1e-6f);
    EXPECT_FLOAT_EQ(out.speed_limit_m_s, c.max_speed_m_s);
}

// A jump of the track does not jump the command: the correction changes at most by the
// acceleration budget per second.
TEST(InterceptGuidance, CorrectionChangesWithinTheAccelerationBudget) {
    InterceptGuidance::Config c;
    InterceptGuidance g;
    g.configure(c);
    const Eigen::Vector2f vehicle(0.f, 0.f), vt(0.f, 4.f);
    g.update(vehicle, Eigen::Vector2f(0.f, 0.f), vt, 0.02f);
    const InterceptGuidance::Outputs out = g.update(vehicle, Eigen::Vector2f(30.f, 0.f), vt, 0.02f);
    const Eigen::Vector2f correction = c.position_gain_1_s * (out.setpoint - vehicle);
    EXPECT_NEAR(correction.norm(), c.max_accel_m_s2 * 0.02f, 1e-5f);
}

// A vehicle that reaches only 85 % of the commanded velocity (drag before its own velocity loop's
// integrator catches up) settles behind a 6 m/s target by the proportional part alone; the
// integral takes that offset away. Its contribution stays within its bound.
TEST(InterceptGuidance, IntegralRemovesTheSteadyLag) {
    for (float ki : {0.f, 0.4f}) {
        InterceptGuidance::Config c;
        c.integral_gain_1_s2 = ki;
        InterceptGuidance g;
        g.configure(c);
        Eigen::Vector2f p(0.f, -2.f), target(0.f, 0.f);
        const Eigen::Vector2f vt(0.f, 6.f);
        for (int k = 0; k < 50 * 60; ++k) {
            const InterceptGuidance::Outputs out = g.update(p, target, vt, 0.02f);
            const Eigen::Vector2f cmd = c.position_gain_1_s * (out.setpoint - p) + out.velocity_ff;
            p += 0.85f * cmd * 0.02f;
            target += vt * 0.02f;
        }
        const float lag = (target - p).norm();
        if (ki == 0.f) EXPECT_GT(lag, 1.f);
        else EXPECT_LT(lag, 0.05f);
        EXPECT_LE(g.integral().norm(), c.integral_max_m_s + 1e-5f);
    }
}

// A vehicle that cannot move (held, or blown against a wall) 2 m from a parked target, inside
// the integral's radius for a minute: unbounded, the integral would ask 0.4 x 2 x 60 = 48 m/s;
// it stops at integral_max_m_s, pointing at the target.
TEST(InterceptGuidance, IntegralStopsAtItsBound) {
    InterceptGuidance::Config c;
    InterceptGuidance g;
    g.configure(c);
    const Eigen::Vector2f p(0.f, 0.f), target(2.f, 0.f), vt(0.f, 0.f);
    for (int k = 0; k < 50 * 60; ++k) g.update(p, target, vt, 0.02f);
    EXPECT_NEAR(g.integral().norm(), c.integral_max_m_s, 1e-4f);
    EXPECT_GT(g.integral().x(), 0.f);
    EXPECT_NEAR(g.integral().y(), 0.f, 1e-5f);
}
