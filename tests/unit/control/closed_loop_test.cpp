#include <gtest/gtest.h>

#include <cmath>

#include "firmware/modules/control/attitude_controller.hpp"
#include "firmware/modules/control/mixer.hpp"
#include "firmware/modules/control/rate_controller.hpp"
#include "firmware/modules/control/velocity_controller.hpp"
#include "rigid_body.hpp"

using namespace control;

namespace {
using test_support::kG;

// A point mass whose specific force is the thrust vector, thrust proportional to throttle and
// hover at hover_throttle; a constant disturbance acceleration stands for wind.
struct PointMass {
    Eigen::Vector3f p = Eigen::Vector3f::Zero(), v = Eigen::Vector3f::Zero(), a = Eigen::Vector3f::Zero();
    void step(const Eigen::Vector3f& thrust, float hover, const Eigen::Vector3f& disturbance, float dt) {
        a = thrust * (kG / hover) + Eigen::Vector3f(0.f, 0.f, kG) + disturbance;
        v += a * dt;
        p += v * dt;
    }
};

using test_support::RigidBody;
}  // namespace

// The velocity loop on a point mass reaches its setpoint and, thanks to the integrator, removes
// the offset a steady wind would leave under pure P.
TEST(VelocityController, PointMassReachesSetpointAgainstWind) {
    VelocityController vc;
    VelocityController::Config cfg;
    vc.configure(cfg);
    PointMass m;
    const Eigen::Vector3f wind(0.8f, -0.5f, 0.f), v_sp(3.f, 1.f, -1.f);
    const float dt = 0.004f;
    for (int k = 0; k < 20 * 250; ++k) m.step(vc.update(v_sp, m.v, m.a, dt), cfg.hover_throttle, wind, dt);
    EXPECT_LT((m.v - v_sp).norm(), 0.02f);
}

TEST(VelocityController, ThrustLimitsAndTilt) {
    VelocityController vc;
    VelocityController::Config cfg;
    vc.configure(cfg);
    // A huge horizontal demand: tilt limited, vertical thrust kept for hover.
    const Eigen::Vector3f t = vc.update(Eigen::Vector3f(50.f, 0.f, 0.f), Eigen::Vector3f::Zero(),
                                        Eigen::Vector3f::Zero(), 0.004f);
    EXPECT_NEAR(t.z(), -cfg.hover_throttle, 1e-5f);
    EXPECT_NEAR(std::atan2(t.head<2>().norm(), -t.z()), cfg.max_tilt_rad, 1e-4f);
    EXPECT_LE(t.norm(), cfg.thrust_max + 1e-5f);
    // A dive demand is limited by the maximum acceleration (8 m/s^2 < g), so some thrust remains.
    VelocityController vc2;
    vc2.configure(cfg);
    const Eigen::Vector3f t2 = vc2.update(Eigen::Vector3f(0.f, 0.f, 50.f), Eigen::Vector3f::Zero(),
                                          Eigen::Vector3f::Zero(), 0.004f);
    EXPECT_NEAR(t2.z(), -cfg.hover_throttle * (1.f - cfg.max_accel_m_s2 / kG), 1e-6f);
    // With a larger acceleration allowance the minimum thrust clamps it.
    cfg.max_accel_m_s2 = 20.f;
    VelocityController vc3;
    vc3.configure(cfg);
    const Eigen::Vector3f t3 = vc3.update(Eigen::Vector3f(0.f, 0.f, 50.f), Eigen::Vector3f::Zero(),
                                          Eigen::Vector3f::Zero(), 0.004f);
    EXPECT_NEAR(t3.z(), -cfg.thrust_min, 1e-6f);
}

TEST(Attitude, FromThrustVector) {
    const Eigen::Quaternionf level = attitude_from_thrust(Eigen::Vector3f(0.f, 0.f, -0.5f), 0.f);
    EXPECT_NEAR(level.angularDistance(Eigen::Quaternionf::Identity()), 0.f, 1e-5f);
    // Thrust tilted forward (north) is a nose-down pitch; body z stays along -thrust.
    const Eigen::Vector3f t(0.2f, 0.f, -0.5f);
    const Eigen::Quaternionf q = attitude_from_thrust(t, 0.7f);
    EXPECT_LT(((q * Eigen::Vector3f::UnitZ()) + t.normalized()).norm(), 1e-5f);
    EXPECT_NEAR(yaw_of(q), 0.7f, 1e-5f);
}

// The whole cascade on the rigid body: velocity -> thrust vector -> attitude -> rates -> mixer.
// Starting tilted and yawed, it levels out, turns to the commanded heading and flies the commanded
// velocity; every throttle stays inside 0..1.
TEST(Cascade, RigidBodyFliesVelocitySetpoint) {
    VelocityController vc;
    VelocityController::Config vcfg;
    vc.configure(vcfg);
    AttitudeController att;
    RateController rate;
    rate.configure(RateController::Config{});
    QuadXMixer mixer;
    RigidBody body;
    body.floor_z = 1e9f;  // free flight, no ground
    body.motor.setConstant(0.5f);
    body.q = Eigen::Quaternionf(Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitX()) *
                                Eigen::AngleAxisf(-0.3f, Eigen::Vector3f::UnitY()));
    const Eigen::Vector3f v_sp(2.f, -1.f, -0.5f);
    const float yaw_sp = 1.0f, dt = 0.004f;
    float max_tilt = 0.f;
    for (int k = 0; k < 15 * 250; ++k) {
        const Eigen::Vector3f thrust = vc.update(v_sp, body.v, body.a, dt);
        const Eigen::Quaternionf q_sp = attitude_from_thrust(thrust, yaw_sp);
        const Eigen::Vector3f rates_sp = att.update(body.q, q_sp);
        const Eigen::Vector3f torque = rate.update(rates_sp, body.w, Eigen::Vector3f::Zero(), dt);
        const float collective = thrust.dot(-(body.q * Eigen::Vector3f::UnitZ()));
        const QuadXMixer::Result out = mixer.mix(torque, collective);
        ASSERT_LE(out.throttle.maxCoeff(), 1.f);
        ASSERT_GE(out.throttle.minCoeff(), 0.f);
        body.step(out.throttle, dt);
        if (k > 5 * 250) max_tilt = std::fmax(max_tilt, std::acos(std::fmin(1.f, (body.q * Eigen::Vector3f::UnitZ()).z())));
    }
    EXPECT_LT((body.v - v_sp).norm(), 0.05f);
    EXPECT_NEAR(yaw_of(body.q), yaw_sp, 0.02f);
    EXPECT_LT(body.w.norm(), 0.02f);
    EXPECT_LT(max_tilt, 0.2f);  // steady flight needs only a small tilt (no drag in this model)
}
