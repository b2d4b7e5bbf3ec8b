#include "sim_host/world/simulation.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <gtest/gtest.h>

namespace {

using sim::Vec3;

sim::SimConfig noiseless() {
    sim::SimConfig c;
    c.imu.gyro_noise_rad_s = c.imu.gyro_bias_rad_s = 0;
    c.imu.accel_noise_m_s2 = c.imu.accel_bias_m_s2 = 0;
    c.position_fix.position_noise_m = c.position_fix.velocity_noise_m_s = 0;
    return c;
}

TEST(SimSimulation, MotionlessOnTheGroundImuReadsMinusG) {
    sim::Simulation sim(noiseless(), 1);
    for (int i = 0; i < 1000; ++i) sim.step();
    const auto& imu = sim.imu().sample;
    EXPECT_NEAR(imu.accel_m_s2[0], 0.0, 1e-4);
    EXPECT_NEAR(imu.accel_m_s2[1], 0.0, 1e-4);
    EXPECT_NEAR(imu.accel_m_s2[2], -9.80665, 1e-4);
    for (float g : imu.gyro_rad_s) EXPECT_NEAR(g, 0.0, 1e-6);
    EXPECT_TRUE(sim.vehicle_contact().ground);
    EXPECT_FALSE(sim.vehicle_contact().platform);
}

TEST(SimSimulation, ImuSensesOnlyThrustWhateverTheAttitude) {
    // In the air an accelerometer senses the non-gravitational force per mass: here the rotor
    // thrust, 4 Tmax throttle / m along body -z, for any roll and yaw (drag is zero at rest).
    auto c = noiseless();
    c.start.altitude_m = 50;
    c.imu.rate_hz = 500;  // a sample every step, so it is the step's own value
    sim::Simulation sim(c, 1);
    sim::VehicleState tilted;
    tilted.position_ned = Vec3(0, 0, -50);
    tilted.attitude = sim::rotation_from_euler(0.3, -0.2, M_PI / 2);
    sim.reset_vehicle(tilted, 1.0);
    hal::MotorCommand full;
    full.armed = true;
    for (float& t : full.throttle) t = 1.0f;
    sim.set_motor_command(full);
    sim.step();
    const double expected = -4 * c.vehicle.thrust_max_n / c.vehicle.mass_kg;
    const auto& imu = sim.imu().sample;
    EXPECT_NEAR(imu.accel_m_s2[0], 0.0, 1e-4);
    EXPECT_NEAR(imu.accel_m_s2[1], 0.0, 1e-4);
    EXPECT_NEAR(imu.accel_m_s2[2], expected, 1e-4);
    // The same thrust seen in NED: the body z axis rotated, plus gravity.
    const Vec3 a = sim.vehicle_acceleration_ned();
    const Vec3 hand = tilted.attitude * Vec3(0, 0, expected) + Vec3(0, 0, 9.80665);
    EXPECT_NEAR((a - hand).norm(), 0.0, 1e-3);
}

TEST(SimSimulation, FreeFallImuReadsZeroAndGyroSeesRotation) {
    auto c = noiseless();
    c.start.altitude_m = 50;
    c.vehicle.drag_xy_n_s_m = c.vehicle.drag_z_n_s_m = c.vehicle.angular_drag_n_m_s = 0;
    sim::Simulation sim(c, 1);
    sim::VehicleState spinning = sim.vehicle();
    spinning.angular_velocity_frd = Vec3(0, 0, 1.0);  // yawing right at 1 rad/s
    sim.reset_vehicle(spinning, 0.0);
    for (int i = 0; i < 100; ++i) sim.step();
    const auto& imu = sim.imu().sample;
    for (float a : imu.accel_m_s2) EXPECT_NEAR(a, 0.0, 1e-6);
    EXPECT_NEAR(imu.gyro_rad_s[2], 1.0, 1e-6);
    EXPECT_NEAR(imu.gyro_rad_s[0], 0.0, 1e-6);
    // After 0.2 s at 1 rad/s the heading is 0.2 rad (east of north).
    const auto r = sim.vehicle().attitude;
    EXPECT_NEAR(std::atan2(r(1, 0), r(0, 0)), 0.2, 1e-6);
}

TEST(SimSimulation, ImuNoiseAndBiasMatchTheirParameters) {
    sim::SimConfig c;
    c.imu.gyro_bias_rad_s = 0.01;
    sim::Simulation sim(c, 12);
    for (int i = 0; i < 500; ++i) sim.step();  // settle on the ground
    Vec3 sum = Vec3::Zero(), sum2 = Vec3::Zero(), acc = Vec3::Zero();
    int n = 0;
    for (int i = 0; i < 20000; ++i) {
        sim.step();
        if (!sim.imu().fresh) continue;
        const auto& s = sim.imu().sample;
        const Vec3 g(s.gyro_rad_s[0], s.gyro_rad_s[1], s.gyro_rad_s[2]);
        sum += g;
        sum2 += g.cwiseProduct(g);
        acc += Vec3(s.accel_m_s2[0], s.accel_m_s2[1], s.accel_m_s2[2]);
        ++n;
    }
    ASSERT_EQ(n, 10000);
    // The world is still, so the mean is the bias drawn at start and the spread is the noise.
    // Bias estimate error is 0.003 / sqrt(n) = 3e-5.
    const Vec3 mean = sum / n;
    EXPECT_LT((mean - sim.imu_model().gyro_bias()).cwiseAbs().maxCoeff(), 2e-4);
    EXPECT_GT(sim.imu_model().gyro_bias().norm(), 1e-4);  // a bias was drawn
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::sqrt(sum2[k] / n - mean[k] * mean[k]), 0.003, 2e-4);
    const Vec3 acc_mean = acc / n;
    const Vec3 expected = Vec3(0, 0, -9.80665) + sim.imu_model().accel_bias();
    EXPECT_LT((acc_mean - expected).cwiseAbs().maxCoeff(), 3e-3);
}

TEST(SimSimulation, SensorRatesOverOneSecond) {
    sim::Simulation sim(sim::SimConfig{}, 1);
    int imu = 0, fix = 0, sonar = 0;
    for (int i = 0; i < 500; ++i) {
        sim.step();
        imu += sim.imu().fresh;
        fix += sim.position_fix().fresh;
        sonar += sim.sonar().fresh;
    }
    // Each schedule fires at the first step, then every period: t = 0.002 s, then k * period.
    // The fix is delivered SIM_POS_DELAY (0.1 s) after it is measured: the one of 1 s is not in.
    EXPECT_EQ(imu, 1 + 250);
    EXPECT_EQ(fix, 1 + 9);
    EXPECT_EQ(sonar, 1 + 20);
    EXPECT_EQ(sim.imu().count, 251u);
    EXPECT_EQ(sim.time_us(), 1000000u);
    EXPECT_EQ(sim.imu().sample.timestamp_us, 1000000u);
}

TEST(SimSimulation, PositionFixNoiseMatchesItsStatedStd) {
    sim::SimConfig c;
    c.position_fix.position_noise_m = 0.3;
    c.position_fix.rate_hz = 250;
    sim::Simulation sim(c, 8);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int i = 0; i < 20000; ++i) {
        sim.step();
        if (!sim.position_fix().fresh) continue;
        const auto& f = sim.position_fix().sample;
        EXPECT_TRUE(f.valid);
        EXPECT_FLOAT_EQ(f.position_std_m, 0.3f);
        const double e = f.position_m[0] - sim.vehicle().position_ned.x();
        sum += e;
        sum2 += e * e;
        ++n;
    }
    EXPECT_NEAR(sum / n, 0.0, 0.02);
    EXPECT_NEAR(std::sqrt(sum2 / n), 0.3, 0.015);
}

TEST(SimSimulation, PlatformDrawnInsideItsRegion) {
    sim::SimConfig c;
    double lo = 10, hi = 0;
    for (uint64_t seed = 1; seed <= 40; ++seed) {
        sim::Simulation sim(c, seed);
        const Vec3 top = sim.platform_top_centre_ned();
        EXPECT_LE(std::fabs(top.x() - 0.0), 1.5);
        EXPECT_LE(std::fabs(top.y() - 100.0), 1.5);
        EXPECT_GE(sim.platform_height_m(), 0.8);
        EXPECT_LE(sim.platform_height_m(), 1.3);
        EXPECT_EQ(top.z(), -sim.platform_height_m());
        lo = std::fmin(lo, sim.platform_height_m());
        hi = std::fmax(hi, sim.platform_height_m());
    }
    EXPECT_LT(lo, 0.9);  // the draw spans its range
    EXPECT_GT(hi, 1.2);
}

TEST(SimSimulation, LandsAndRestsOnThePlatform) {
    auto c = noiseless();
    c.platform.region_size_m = 0;
    sim::Simulation sim(c, 3);
    sim::VehicleState above;
    above.position_ned = sim.platform_top_centre_ned() + Vec3(0, 0, -1.0);
    sim.reset_vehicle(above, 0.0);
    for (int i = 0; i < 1500; ++i) sim.step();
    EXPECT_TRUE(sim.vehicle_contact().platform);
    EXPECT_FALSE(sim.vehicle_contact().ground);
    EXPECT_NEAR(sim.vehicle().position_ned.z(),
                sim.platform_top_centre_ned().z() - 0.5 * c.vehicle.box_size_m.z(), 0.003);
}

TEST(SimSimulation, GimbalIsRateLimited) {
    sim::Simulation sim(sim::SimConfig{}, 1);
    sim.set_gimbal_command(-M_PI / 2, 1.0);
    for (int i = 0; i < 250; ++i) sim.step();  // 0.5 s at 2 rad/s: 1 rad per axis
    EXPECT_NEAR(sim.gimbal_pitch(), -1.0, 1e-9);
    EXPECT_NEAR(sim.gimbal_yaw(), 1.0, 1e-9);
    for (int i = 0; i < 250; ++i) sim.step();
    EXPECT_NEAR(sim.gimbal_pitch(), -M_PI / 2, 1e-9);
    EXPECT_NEAR(sim.gimbal_yaw(), 1.0, 1e-9);
    sim.set_gimbal_command(-3.0, 5.0);  // clamped to the limits: 30 degrees over nadir, +pi
    for (int i = 0; i < 2000; ++i) sim.step();
    EXPECT_NEAR(sim.gimbal_pitch(), -2 * M_PI / 3, 1e-6);
    EXPECT_NEAR(sim.gimbal_yaw(), M_PI, 1e-6);
    EXPECT_TRUE(sim.gimbal_status().online);
}

TEST(SimSimulation, DivergenceIsFlagged) {
    sim::Simulation sim(sim::SimConfig{}, 1);
    for (int i = 0; i < 100; ++i) sim.step();
    EXPECT_FALSE(sim.diverged());
    sim::VehicleState gone;
    gone.position_ned = Vec3(2e5, 0, -10);
    sim.reset_vehicle(gone, 0.0);
    sim.step();
    EXPECT_TRUE(sim.diverged());
}

TEST(SimSimulation, RejectsAnInconsistentConfig) {
    sim::SimConfig c;
    c.platform.height_min_m = 2.0;
    c.platform.height_max_m = 1.0;
    EXPECT_THROW(sim::Simulation(c, 1), std::invalid_argument);
}

// A run with throttle changes, to compare bit for bit.
struct Trace {
    std::vector<double> values;
    void add(const Vec3& v) { values.insert(values.end(), {v.x(), v.y(), v.z()}); }
    void add(const float* p, int n) {
        for (int i = 0; i < n; ++i) values.push_back(p[i]);
    }
};

struct Flight {
    Trace truth;    // vehicle and truck
    Trace sensors;  // everything drawn with noise
};

Flight fly(uint64_t seed, int steps) {
    sim::Simulation sim(sim::SimConfig{}, seed);
    Flight r;
    for (int i = 0; i < steps; ++i) {
        hal::MotorCommand cmd;
        cmd.armed = true;
        const double base = i < 500 ? 0.7 : 0.5;
        for (int m = 0; m < 4; ++m) cmd.throttle[m] = static_cast<float>(base + 0.01 * (m % 2));
        sim.set_motor_command(cmd);
        sim.set_gimbal_command(-1.0, 0.5);
        sim.step();
        const auto s = sim.vehicle();
        r.truth.add(s.position_ned);
        r.truth.add(s.velocity_ned);
        r.truth.add(s.angular_velocity_frd);
        r.truth.add(sim.truck().position_ned);
        if (sim.imu().fresh) {
            r.sensors.add(sim.imu().sample.accel_m_s2, 3);
            r.sensors.add(sim.imu().sample.gyro_rad_s, 3);
        }
        if (sim.position_fix().fresh) r.sensors.add(sim.position_fix().sample.position_m, 3);
        if (sim.sonar().fresh) r.sensors.add(&sim.sonar().sample.distance_m, 1);
    }
    r.truth.add(sim.platform_top_centre_ned());
    return r;
}

bool bit_identical(const Trace& a, const Trace& b) {
    return a.values.size() == b.values.size() &&
           std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(double)) == 0;
}

double fraction_differing(const Trace& a, const Trace& b) {
    size_t differ = 0;
    for (size_t i = 0; i < a.values.size(); ++i) differ += a.values[i] != b.values[i];
    return static_cast<double>(differ) / a.values.size();
}

TEST(SimSimulation, SameSeedBitIdenticalDifferentSeedDiffers) {
    const Flight a = fly(17, 5000), b = fly(17, 5000), c = fly(18, 5000);
    EXPECT_TRUE(bit_identical(a.truth, b.truth));
    EXPECT_TRUE(bit_identical(a.sensors, b.sensors));
    ASSERT_GT(a.sensors.values.size(), 7000u);
    ASSERT_EQ(a.sensors.values.size(), c.sensors.values.size());
    // Another seed: other noise on every sample, another truck motion and platform. The
    // vehicle's open-loop flight is noise-free physics and does not depend on the seed.
    EXPECT_GT(fraction_differing(a.sensors, c.sensors), 0.95);  // invalid sonar reads 0 in both
    EXPECT_FALSE(bit_identical(a.truth, c.truth));
}

}  // namespace
