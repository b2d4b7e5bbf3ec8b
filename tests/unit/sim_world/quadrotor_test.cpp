#include "sim_host/world/quadrotor.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sim_host/world/world.hpp"

namespace {

using sim::Vec3;

hal::MotorCommand command(double t1, double t2, double t3, double t4) {
    hal::MotorCommand c;
    c.armed = true;
    c.throttle[0] = static_cast<float>(t1);
    c.throttle[1] = static_cast<float>(t2);
    c.throttle[2] = static_cast<float>(t3);
    c.throttle[3] = static_cast<float>(t4);
    return c;
}

struct Rig {
    explicit Rig(const sim::QuadrotorConfig& qc = {}) : world(sim::WorldConfig{}), quad(world, qc) {}
    void step(int n = 1) {
        for (int i = 0; i < n; ++i) {
            quad.apply_forces(world.dt());
            world.step();
            quad.after_step(world.dt());
        }
    }
    void place_in_air(double altitude, double throttle) {
        sim::VehicleState s;
        s.position_ned = Vec3(0, 0, -altitude);
        quad.reset(s, throttle);
    }
    sim::World world;
    sim::Quadrotor quad;
};

TEST(SimQuadrotor, FreeFallMatchesHalfGTSquared) {
    sim::QuadrotorConfig qc;
    qc.drag_xy_n_s_m = qc.drag_z_n_s_m = 0;  // vacuum, to compare with the closed form
    Rig rig(qc);
    rig.place_in_air(100.0, 0.0);
    rig.quad.set_command(command(0, 0, 0, 0));
    rig.step(1000);  // 2 s
    const double t = 2.0, g = 9.80665;
    const auto s = rig.quad.state();
    // Semi-implicit Euler lands g*t*dt/2 = 0.02 m below the exact parabola after 2 s.
    EXPECT_NEAR(s.position_ned.z() + 100.0, 0.5 * g * t * t, 0.025);
    EXPECT_NEAR(s.velocity_ned.z(), g * t, 1e-9);
    EXPECT_NEAR(rig.quad.acceleration_ned().z(), g, 1e-9);
}

TEST(SimQuadrotor, HoverThrottleHoldsAltitude) {
    Rig rig;
    const auto& c = rig.quad.config();
    const double hover = c.mass_kg * 9.80665 / (4 * c.thrust_max_n);
    EXPECT_NEAR(hover, 0.5, 0.001);  // constants chosen so that hover sits at half throttle
    rig.place_in_air(10.0, hover);
    rig.quad.set_command(command(hover, hover, hover, hover));
    rig.step(1000);
    const auto s = rig.quad.state();
    EXPECT_NEAR(rig.quad.acceleration_ned().z(), 0.0, 1e-6);
    EXPECT_NEAR(s.position_ned.z(), -10.0, 1e-4);
    EXPECT_NEAR(s.angular_velocity_frd.norm(), 0.0, 1e-9);
    // Half throttle gives 4 * thrust_max * 0.5 = 14.71 N against 14.71 N of weight.
    EXPECT_NEAR(4 * rig.quad.rotor_thrust(0), c.mass_kg * 9.80665, 1e-3);
}

TEST(SimQuadrotor, FasterCcwRotorsYawClockwiseSeenFromAbove) {
    Rig rig;
    const auto& c = rig.quad.config();
    rig.place_in_air(20.0, 0.5);
    // CCW rotors (1, 2) faster: their reaction turns the body clockwise = positive NED yaw rate.
    rig.quad.set_command(command(0.55, 0.55, 0.45, 0.45));
    rig.step(250);  // 0.5 s, long after the 20 ms motor lag
    const auto s = rig.quad.state();
    EXPECT_GT(s.angular_velocity_frd.z(), 0.0);
    // Hand value: torque = k * Tmax * (0.55 + 0.55 - 0.45 - 0.45), alpha = torque / Izz.
    const double alpha = c.torque_per_thrust_m * c.thrust_max_n * 0.2 / c.inertia_kg_m2.z();
    EXPECT_NEAR(s.angular_velocity_frd.z(), alpha * 0.5, 0.1 * alpha * 0.5);
    EXPECT_NEAR(s.angular_velocity_frd.x(), 0.0, 1e-6);
    EXPECT_NEAR(s.angular_velocity_frd.y(), 0.0, 1e-6);

    Rig other;
    other.place_in_air(20.0, 0.5);
    other.quad.set_command(command(0.45, 0.45, 0.55, 0.55));
    other.step(250);
    EXPECT_LT(other.quad.state().angular_velocity_frd.z(), 0.0);
}

TEST(SimQuadrotor, RightRotorsFasterRollLeftFrontFasterPitchUp) {
    Rig roll;
    roll.place_in_air(20.0, 0.5);
    roll.quad.set_command(command(0.52, 0.48, 0.48, 0.52));  // 1 and 4 are on the right
    roll.step(100);
    EXPECT_LT(roll.quad.state().angular_velocity_frd.x(), 0.0);
    Rig pitch;
    pitch.place_in_air(20.0, 0.5);
    pitch.quad.set_command(command(0.52, 0.48, 0.52, 0.48));  // 1 and 3 are in front
    pitch.step(100);
    EXPECT_GT(pitch.quad.state().angular_velocity_frd.y(), 0.0);
}

TEST(SimQuadrotor, MotorLagTimeConstantFromStep) {
    sim::QuadrotorConfig qc;
    qc.motor_tau_s = 0.05;
    qc.drag_xy_n_s_m = qc.drag_z_n_s_m = 0;  // so the acceleration check below is exact
    Rig rig(qc);
    rig.place_in_air(50.0, 0.0);
    rig.quad.set_command(command(1, 1, 1, 1));
    // Time at which the rotor speed first passes 1 - 1/e of its step.
    double crossing = -1;
    double previous = 0;
    for (int k = 1; k <= 200 && crossing < 0; ++k) {
        rig.step();
        const double n = rig.quad.rotor_speed(0);
        if (n >= 1.0 - std::exp(-1.0)) {
            // Linear interpolation between the two samples around the crossing.
            const double f = (1.0 - std::exp(-1.0) - previous) / (n - previous);
            crossing = (k - 1 + f) * rig.world.dt();
        }
        previous = n;
    }
    EXPECT_NEAR(crossing, qc.motor_tau_s, 0.002);
    // The same lag seen in the physics: the vertical acceleration one tau after the step
    // follows from thrust = Tmax * n^2 with n = 1 - 1/e.
    Rig again(qc);
    again.place_in_air(50.0, 0.0);
    again.quad.set_command(command(1, 1, 1, 1));
    again.step(25);  // 0.05 s
    const double n = 1.0 - std::exp(-1.0);
    const double expected_up = 4 * qc.thrust_max_n * n * n / qc.mass_kg - 9.80665;
    EXPECT_NEAR(-again.quad.acceleration_ned().z(), expected_up, 1e-6);
}

TEST(SimQuadrotor, BadThrottlesAreClampedAndCounted) {
    Rig rig;
    auto c = command(1.5, -0.2, NAN, 0.3);
    rig.quad.set_command(c);
    EXPECT_EQ(rig.quad.throttle()[0], 1.0);
    EXPECT_EQ(rig.quad.throttle()[1], 0.0);
    EXPECT_EQ(rig.quad.throttle()[2], 0.0);
    EXPECT_FLOAT_EQ(rig.quad.throttle()[3], 0.3f);
    EXPECT_EQ(rig.quad.rejected_values(), 3u);
    c.armed = false;
    rig.quad.set_command(c);
    EXPECT_EQ(rig.quad.throttle()[3], 0.0);
}

TEST(SimQuadrotor, RestsLevelOnTheGround) {
    Rig rig;
    rig.quad.set_command(command(0, 0, 0, 0));
    rig.step(500);
    const auto s = rig.quad.state();
    EXPECT_NEAR(s.position_ned.z(), -0.5 * rig.quad.config().box_size_m.z(), 0.002);
    EXPECT_NEAR(rig.quad.acceleration_ned().norm(), 0.0, 1e-3);
    EXPECT_TRUE(s.attitude.isApprox(sim::Mat3::Identity(), 1e-6));
    EXPECT_TRUE(rig.world.touching(sim::BodyKind::Vehicle, sim::BodyKind::Ground));
}

}  // namespace
