// A hand-written cascaded PD controller and PX4's quad-X mixer fly the simulated vehicle from
// the ground to a hover point with a heading. It checks that motor numbering, spin directions
// and frames agree with the conventions the flight stack assumes (PX4 mixer signs), end to end.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "sim_host/world/simulation.hpp"

namespace {

using sim::Mat3;
using sim::Vec3;

// PX4 quad_x mixer rows (roll, pitch, yaw): motor 1 front-right, 2 rear-left, 3 front-left,
// 4 rear-right. Positive roll = right side down, positive pitch = nose up, positive yaw =
// clockwise seen from above.
constexpr double kMix[4][3] = {{-1, +1, +1}, {+1, -1, +1}, {+1, +1, -1}, {-1, -1, -1}};

hal::MotorCommand control(const sim::VehicleState& s, const Vec3& target, double target_yaw,
                          double hover_throttle) {
    // Position -> desired acceleration -> desired tilt (small-angle, yaw-aware).
    const Vec3 acc = 1.2 * (target - s.position_ned) - 1.8 * s.velocity_ned;
    const Mat3& r = s.attitude;
    const double yaw = std::atan2(r(1, 0), r(0, 0));
    const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    const double roll = std::atan2(r(2, 1), r(2, 2));
    const double c = std::cos(yaw), sn = std::sin(yaw);
    const double acc_fwd = c * acc.x() + sn * acc.y();
    const double acc_right = -sn * acc.x() + c * acc.y();
    const double g = 9.80665;
    const double roll_sp = std::clamp(acc_right / g, -0.4, 0.4);
    const double pitch_sp = std::clamp(-acc_fwd / g, -0.4, 0.4);
    const double thrust = hover_throttle * (1.0 - acc.z() / g) / (std::cos(roll) * std::cos(pitch));
    // Attitude PD on angles and body rates.
    const Vec3& w = s.angular_velocity_frd;
    const double u_roll = 0.6 * (roll_sp - roll) - 0.12 * w.x();
    const double u_pitch = 0.6 * (pitch_sp - pitch) - 0.12 * w.y();
    const double u_yaw = 0.3 * std::remainder(target_yaw - yaw, 2 * M_PI) - 0.15 * w.z();
    hal::MotorCommand cmd;
    cmd.armed = true;
    for (int m = 0; m < 4; ++m) {
        const double t = thrust + kMix[m][0] * u_roll + kMix[m][1] * u_pitch + kMix[m][2] * u_yaw;
        cmd.throttle[m] = static_cast<float>(std::clamp(t, 0.0, 1.0));
    }
    return cmd;
}

TEST(SimClosedLoop, TakesOffAndHoldsAPointAndHeadingWithThePx4Mixer) {
    sim::SimConfig c;
    sim::Simulation sim(c, 5);
    const double hover = c.vehicle.mass_kg * c.world.gravity_m_s2 / (4 * c.vehicle.thrust_max_n);
    const Vec3 target(2.0, -3.0, -5.0);
    const double target_yaw = 0.8;
    bool left_ground = false;
    for (int i = 0; i < 7500; ++i) {  // 15 s
        sim.set_motor_command(control(sim.vehicle(), target, target_yaw, hover));
        sim.step();
        left_ground = left_ground || !sim.vehicle_contact().any();
    }
    EXPECT_TRUE(left_ground);
    const auto s = sim.vehicle();
    EXPECT_LT((s.position_ned - target).norm(), 0.2);
    EXPECT_LT(s.velocity_ned.norm(), 0.1);
    EXPECT_NEAR(std::remainder(std::atan2(s.attitude(1, 0), s.attitude(0, 0)) - target_yaw, 2 * M_PI),
                0.0, 0.05);
    // Hovering: the IMU's accelerometer reads about -g along body z.
    EXPECT_NEAR(sim.imu().sample.accel_m_s2[2], -9.80665, 0.5);
    EXPECT_EQ(sim::World::ode_messages(), 0u);  // the solver had no trouble
    EXPECT_FALSE(sim.diverged());
}

}  // namespace
