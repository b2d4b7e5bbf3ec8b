#include <gtest/gtest.h>

#include <cmath>

#include "sim_host/world/baro_model.hpp"
#include "sim_host/world/simulation.hpp"

namespace {

sim::BaroConfig quiet() {
    sim::BaroConfig c;
    c.drift_pa_s = 0.0;
    c.noise_pa = 0.0;
    c.temp_noise_k = 0.0;
    return c;
}

}  // namespace

// The ICAO standard atmosphere's table (Doc 7488; the U.S. Standard Atmosphere 1976 agrees
// below 11 km): pressure and temperature at geopotential altitudes, to the table's digits.
TEST(IsaAtmosphere, MatchesTheStandardTable) {
    EXPECT_NEAR(sim::isa_pressure_pa(0.0), 101325.0, 1e-9);
    EXPECT_NEAR(sim::isa_pressure_pa(1000.0), 89874.6, 0.5);
    EXPECT_NEAR(sim::isa_pressure_pa(2000.0), 79495.2, 0.5);
    EXPECT_NEAR(sim::isa_pressure_pa(5000.0), 54019.9, 0.5);
    EXPECT_NEAR(sim::isa_pressure_pa(11000.0), 22632.1, 0.5);
    EXPECT_DOUBLE_EQ(sim::isa_temperature_k(0.0), 288.15);
    EXPECT_NEAR(sim::isa_temperature_k(1000.0), 281.65, 1e-9);
    EXPECT_NEAR(sim::isa_temperature_k(11000.0), 216.65, 1e-9);
}

// Hydrostatic balance, dp/dh = -rho g with the ideal gas's rho = p / (R T): 12.0 Pa a metre at
// sea level (1.225 kg/m^3), 9.6 Pa at 2000 m (1.0066 kg/m^3, the table's density).
TEST(IsaAtmosphere, PressureFallsByTheWeightOfTheAirAbove) {
    for (double h : {0.0, 2000.0}) {
        const double slope = (sim::isa_pressure_pa(h + 0.5) - sim::isa_pressure_pa(h - 0.5)) / 1.0;
        const double rho = sim::isa_pressure_pa(h) / (287.05287 * sim::isa_temperature_k(h));
        EXPECT_NEAR(slope, -rho * 9.80665, 1e-3) << h;
    }
    EXPECT_NEAR(sim::isa_pressure_pa(0.0) / (287.05287 * sim::isa_temperature_k(0.0)), 1.225, 1e-3);
    EXPECT_NEAR(sim::isa_pressure_pa(2000.0) / (287.05287 * sim::isa_temperature_k(2000.0)), 1.0066, 1e-3);
}

TEST(BaroModel, ReadsTheIsaAtTheTrueAltitudePlusItsOffset) {
    sim::BaroConfig c = quiet();
    c.field_altitude_m = 1000.0;
    c.offset_pa = 30.0;
    c.temp_offset_k = 5.0;
    sim::BaroModel m(c, 1);
    hal::BaroSample s;
    ASSERT_TRUE(m.step(2000, 0.0, s));
    EXPECT_EQ(s.timestamp_us, 2000u);
    EXPECT_NEAR(s.pressure_pa, 89874.6 + 30.0, 0.5);
    EXPECT_NEAR(s.temperature_k, 281.65 + 5.0, 1e-3);
    EXPECT_EQ(s.pressure_var_pa2, 0.f);
}

// 0.01 Pa/s: a metre's worth of pressure (12 Pa at sea level) in 20 minutes.
TEST(BaroModel, DriftsLinearlyWithTime) {
    sim::BaroConfig c = quiet();
    c.drift_pa_s = 0.01;
    sim::BaroModel m(c, 1);
    hal::BaroSample s;
    ASSERT_TRUE(m.step(0, 10.0, s));
    const float at_start = s.pressure_pa;
    ASSERT_TRUE(m.step(1200000000ull, 10.0, s));  // 1200 s later
    EXPECT_NEAR(s.pressure_pa - at_start, 12.0, 0.02);
}

TEST(BaroModel, SamplesAtItsRate) {
    sim::BaroModel m(quiet(), 1);
    hal::BaroSample s;
    int n = 0;
    for (uint64_t t = 2000; t <= 1000000; t += 2000) n += m.step(t, 0.0, s) ? 1 : 0;
    EXPECT_EQ(n, 51);  // at the first step (2 ms), then every 20 ms: 20 ms .. 1 s
}

TEST(BaroModel, NoiseHasItsStandardDeviationAndVariance) {
    sim::BaroConfig c = quiet();
    c.noise_pa = 2.0;
    sim::BaroModel m(c, 7);
    hal::BaroSample s;
    double sum = 0, sum2 = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        m.step(static_cast<uint64_t>(k) * 20000u, 0.0, s);
        const double e = s.pressure_pa - 101325.0;
        sum += e;
        sum2 += e * e;
    }
    const double mean = sum / n;
    EXPECT_NEAR(mean, 0.0, 0.1);  // 5 standard errors (2 / sqrt(20000) = 0.014), float32 included
    EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 2.0, 0.05);
    EXPECT_EQ(s.pressure_var_pa2, 4.f);
}

// The barometer draws from a stream of its own: every other sensor's sequence is the same with
// the barometer on or off, so adding it left the flights of every seed as they were.
TEST(BaroModel, ItsDrawsLeaveTheOtherSensorsUntouched) {
    sim::SimConfig on;
    sim::SimConfig off;
    off.baro.rate_hz = 0.0;
    sim::Simulation a(on, 3);
    sim::Simulation b(off, 3);
    int baro_samples = 0, imu_samples = 0;
    for (int k = 0; k < 500; ++k) {
        a.step();
        b.step();
        baro_samples += a.baro().fresh ? 1 : 0;
        EXPECT_FALSE(b.baro().fresh);
        ASSERT_EQ(a.imu().fresh, b.imu().fresh);
        if (!a.imu().fresh) continue;
        ++imu_samples;
        for (int i = 0; i < 3; ++i) {
            ASSERT_EQ(a.imu().sample.gyro_rad_s[i], b.imu().sample.gyro_rad_s[i]);
            ASSERT_EQ(a.imu().sample.accel_m_s2[i], b.imu().sample.accel_m_s2[i]);
        }
    }
    EXPECT_EQ(baro_samples, 51);  // one second at 50 Hz, and the first step's
    EXPECT_GT(imu_samples, 100);
}
