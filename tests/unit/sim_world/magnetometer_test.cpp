#include "sim_host/world/magnetometer_model.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sim_host/world/simulation.hpp"

namespace {

using sim::Mat3;
using sim::Vec3;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

sim::MagnetometerConfig quiet() {
    sim::MagnetometerConfig c;  // defaults: 0.5 G, declination 3 deg, inclination 60 deg
    c.noise_gauss = 0.0;
    return c;
}

// The reading, written out by hand: strength s, declination d, inclination i give the NED field
// s (cos i cos d, cos i sin d, sin i); yaw psi turns the body so that it sees the horizontal part
// at d - psi; roll phi about body x mixes y and z.
Vec3 closed_form(const sim::MagnetometerConfig& c, double roll, double yaw) {
    const double s = c.strength_gauss, d = c.declination_deg * kDeg, i = c.inclination_deg * kDeg;
    const double h = s * std::cos(i);
    const double x = h * std::cos(d - yaw);
    const double y0 = h * std::sin(d - yaw);
    const double z0 = s * std::sin(i);
    const double y = std::cos(roll) * y0 + std::sin(roll) * z0;
    const double z = -std::sin(roll) * y0 + std::cos(roll) * z0;
    return Vec3(x, y, z) + c.bias_gauss;
}

TEST(SimMagnetometer, LevelFacingNorthReadsTheEarthFieldPlusHardIron) {
    const sim::MagnetometerConfig c = quiet();
    sim::Rng rng(1);
    sim::MagnetometerModel mag(c, rng);
    hal::MagSample s;
    ASSERT_TRUE(mag.step(2000, Mat3::Identity(), 10.0, s));
    const double ci = std::cos(60 * kDeg), si = std::sin(60 * kDeg);
    const double cd = std::cos(3 * kDeg), sd = std::sin(3 * kDeg);
    EXPECT_NEAR(s.field_gauss[0], 0.5 * ci * cd + 0.02, 1e-6);
    EXPECT_NEAR(s.field_gauss[1], 0.5 * ci * sd - 0.01, 1e-6);
    EXPECT_NEAR(s.field_gauss[2], 0.5 * si + 0.015, 1e-6);
    EXPECT_EQ(s.timestamp_us, 2000u);
}

TEST(SimMagnetometer, RotatesWithTheAttitude) {
    const sim::MagnetometerConfig c = quiet();
    sim::Rng rng(1);
    sim::MagnetometerModel mag(c, rng);
    for (double yaw : {0.0, 0.5, kPi / 2, -2.0, kPi}) {
        for (double roll : {0.0, 0.3, -1.0}) {
            const Vec3 got = mag.ideal(sim::rotation_from_euler(roll, 0.0, yaw), 10.0);
            const Vec3 want = closed_form(c, roll, yaw);
            EXPECT_LT((got - want).norm(), 1e-12) << "roll " << roll << " yaw " << yaw;
        }
    }
    // Facing magnetic north (yaw = declination), level: no field along body y but the hard iron.
    const Vec3 north = mag.ideal(sim::rotation_from_euler(0, 0, 3 * kDeg), 10.0);
    EXPECT_NEAR(north.y(), c.bias_gauss.y(), 1e-12);
    EXPECT_NEAR(north.x(), 0.5 * std::cos(60 * kDeg) + c.bias_gauss.x(), 1e-12);
}

TEST(SimMagnetometer, GroundDisturbanceFadesToZeroAtItsHeight) {
    sim::MagnetometerConfig c = quiet();
    c.disturbance_gauss = 0.2;
    c.disturbance_height_m = 2.0;
    c.disturbance_azimuth_deg = 90.0;  // towards east
    EXPECT_LT((sim::ground_disturbance_ned(c, 0.0) - Vec3(0, 0.2, 0)).norm(), 1e-12);
    EXPECT_LT((sim::ground_disturbance_ned(c, -0.05) - Vec3(0, 0.2, 0)).norm(), 1e-12);  // landed
    EXPECT_LT((sim::ground_disturbance_ned(c, 1.0) - Vec3(0, 0.1, 0)).norm(), 1e-12);
    EXPECT_EQ(sim::ground_disturbance_ned(c, 2.0), Vec3::Zero());
    EXPECT_EQ(sim::ground_disturbance_ned(c, 30.0), Vec3::Zero());
    sim::Rng rng(1);
    sim::MagnetometerModel mag(c, rng);
    const Mat3 level = Mat3::Identity();
    EXPECT_LT((mag.ideal(level, 2.5) - closed_form(quiet(), 0, 0)).norm(), 1e-12);
    EXPECT_NEAR(mag.ideal(level, 0.0).y() - mag.ideal(level, 2.5).y(), 0.2, 1e-12);
    c.disturbance_gauss = 0.0;  // off by default
    EXPECT_EQ(sim::ground_disturbance_ned(c, 0.0), Vec3::Zero());
}

TEST(SimMagnetometer, NoiseHasItsStdAndThreeDrawsPerSample) {
    sim::MagnetometerConfig c;
    c.noise_gauss = 0.003;
    sim::Rng rng(5), twin(5);
    sim::MagnetometerModel mag(c, rng);
    const Vec3 clean = mag.ideal(Mat3::Identity(), 10.0);
    double sum2 = 0;
    const int n = 4000;
    hal::MagSample s;
    for (int k = 0; k < n; ++k) {
        ASSERT_TRUE(mag.step(20000u * (k + 1), Mat3::Identity(), 10.0, s));
        for (int i = 0; i < 3; ++i) {
            const double e = s.field_gauss[i] - clean[i];
            sum2 += e * e;
        }
    }
    EXPECT_NEAR(std::sqrt(sum2 / (3 * n)), 0.003, 1e-4);
    for (int k = 0; k < 3 * n; ++k) twin.gaussian();
    EXPECT_EQ(rng.next_u64(), twin.next_u64());  // the stream moved by exactly 3 draws a sample
}

TEST(SimMagnetometer, SimulationSamplesAtFiftyHertzOnTheGround) {
    sim::SimConfig c;
    c.magnetometer.noise_gauss = 0.0;
    sim::Simulation sim(c, 3);
    int fresh = 0;
    for (int k = 0; k < 500; ++k) {  // one second of 2 ms steps
        sim.step();
        fresh += sim.magnetometer().fresh;
    }
    EXPECT_EQ(fresh, 1 + 50);
    EXPECT_EQ(sim.magnetometer().count, 51u);
    const hal::MagSample& s = sim.magnetometer().sample;
    const Vec3 want = closed_form(c.magnetometer, 0, 0);  // standing level, facing north
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.field_gauss[i], want[i], 1e-3);
}

}  // namespace
