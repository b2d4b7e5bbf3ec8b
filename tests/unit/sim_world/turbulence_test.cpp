#include "sim_host/world/turbulence.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim_host/world/rng.hpp"
#include "sim_host/world/simulation.hpp"

namespace {

using sim::Vec3;

// MIL-HDBK-1797 low altitude at h = 100 ft, worked by hand: 0.177 + 0.000823 * 100 = 0.2593;
// L_u = L_v = 100 / 0.2593^1.2 = 505.17 ft; L_w = h = 100 ft; sigma_w = 0.1 W20;
// sigma_u = sigma_v = sigma_w / 0.2593^0.4 = 1.7158 sigma_w.
TEST(SimTurbulence, LowAltitudeScalesAsTheHandbookGivesThem) {
    const double h_m = 100 * 0.3048;
    const sim::DrydenScales s = sim::dryden_low_altitude(h_m, 10.0);
    EXPECT_NEAR(s.length_w_m, 30.48, 1e-9);
    EXPECT_NEAR(s.length_u_m / 0.3048, 505.17, 0.01);
    EXPECT_EQ(s.length_v_m, s.length_u_m);
    EXPECT_NEAR(s.sigma_w_m_s, 1.0, 1e-12);
    EXPECT_NEAR(s.sigma_u_m_s, 1.7158, 1e-4);
    EXPECT_EQ(s.sigma_v_m_s, s.sigma_u_m_s);
    // On the ground it is taken at 10 ft: L_w = 3.048 m, not zero.
    EXPECT_NEAR(sim::dryden_low_altitude(0.0, 10.0).length_w_m, 3.048, 1e-12);
}

struct Moments {
    double variance = 0;
    std::vector<double> autocorrelation;  // normalised, at the lags asked for
};

// Sample variance and normalised autocorrelation of one gust component over n steps.
Moments measure(int component, double dt, double height_m, double airspeed, long n, const std::vector<long>& lags) {
    sim::Rng rng(7);
    sim::DrydenTurbulence turbulence(10.0, rng);
    std::vector<double> x(static_cast<size_t>(n));
    for (double& xi : x) xi = turbulence.step(dt, height_m, airspeed)[component];
    Moments m;
    double mean = 0;
    for (double xi : x) mean += xi;
    mean /= static_cast<double>(n);
    for (double xi : x) m.variance += (xi - mean) * (xi - mean);
    m.variance /= static_cast<double>(n);
    for (long lag : lags) {
        double sum = 0;
        for (long i = 0; i + lag < n; ++i) sum += (x[static_cast<size_t>(i)] - mean) * (x[static_cast<size_t>(i + lag)] - mean);
        m.autocorrelation.push_back(sum / static_cast<double>(n - lag) / m.variance);
    }
    return m;
}

// Over 20000 correlation times the sample variance scatters by about sqrt(2 T / total) = 1 %
// and the autocorrelation at a lag by about as much: the bands are four of those.
constexpr double kDt = 0.02;
constexpr long kSteps = 1000000;  // 20000 s
constexpr long kLagT = 50;        // 1 s = T
constexpr long kLag2T = 100;

// u: first order, R(tau) = sigma^2 exp(-tau / T) with T = L_u / V.
TEST(SimTurbulence, LongitudinalVarianceAndCorrelationTimeMatchTheModel) {
    const double h = 100 * 0.3048;
    const sim::DrydenScales s = sim::dryden_low_altitude(h, 10.0);
    const double airspeed = s.length_u_m / 1.0;  // T = 1 s
    const Moments m = measure(0, kDt, h, airspeed, kSteps, {kLagT, kLag2T});
    EXPECT_NEAR(m.variance / (s.sigma_u_m_s * s.sigma_u_m_s), 1.0, 0.04);
    EXPECT_NEAR(m.autocorrelation[0], std::exp(-1.0), 0.04);
    EXPECT_NEAR(m.autocorrelation[1], std::exp(-2.0), 0.04);
}

// v and w: R(tau) = sigma^2 (1 - tau / (2 T)) exp(-tau / T): e^-1 / 2 at T and zero at 2 T.
TEST(SimTurbulence, LateralAndVerticalVarianceAndCorrelationMatchTheModel) {
    const double h = 100 * 0.3048;
    const sim::DrydenScales s = sim::dryden_low_altitude(h, 10.0);
    const Moments v = measure(1, kDt, h, s.length_v_m, kSteps, {kLagT, kLag2T});
    EXPECT_NEAR(v.variance / (s.sigma_v_m_s * s.sigma_v_m_s), 1.0, 0.04);
    EXPECT_NEAR(v.autocorrelation[0], 0.5 * std::exp(-1.0), 0.04);
    EXPECT_NEAR(v.autocorrelation[1], 0.0, 0.04);
    const Moments w = measure(2, kDt, h, s.length_w_m, kSteps, {kLagT, kLag2T});
    EXPECT_NEAR(w.variance / (s.sigma_w_m_s * s.sigma_w_m_s), 1.0, 0.04);
    EXPECT_NEAR(w.autocorrelation[0], 0.5 * std::exp(-1.0), 0.04);
    EXPECT_NEAR(w.autocorrelation[1], 0.0, 0.04);
}

// The discretisation is exact, not a small-step approximation: at a step of half the
// correlation time (a forward-Euler filter would be 20 % off there) the variance and the
// correlation at T still match.
TEST(SimTurbulence, ExactAtACoarseStep) {
    const double h = 100 * 0.3048;
    const sim::DrydenScales s = sim::dryden_low_altitude(h, 10.0);
    const Moments v = measure(1, 0.5, h, s.length_v_m, 200000, {2, 4});
    EXPECT_NEAR(v.variance / (s.sigma_v_m_s * s.sigma_v_m_s), 1.0, 0.04);
    EXPECT_NEAR(v.autocorrelation[0], 0.5 * std::exp(-1.0), 0.03);
    EXPECT_NEAR(v.autocorrelation[1], 0.0, 0.03);
    const Moments u = measure(0, 0.5, h, s.length_u_m, 200000, {2});
    EXPECT_NEAR(u.variance / (s.sigma_u_m_s * s.sigma_u_m_s), 1.0, 0.04);
    EXPECT_NEAR(u.autocorrelation[0], std::exp(-1.0), 0.03);
}

// A slow airspeed is clamped to 1 m/s: the gust still decorrelates (over L / 1 m/s).
TEST(SimTurbulence, HoveringStillDecorrelatesAtTheMinimumAirspeed) {
    const double h = 10 * 0.3048;                              // L_w = 3.048 m: T_w = 3.048 s at 1 m/s
    const Moments w = measure(2, kDt, h, 0.0, kSteps, {152});  // lag 3.04 s ~ T
    EXPECT_NEAR(w.autocorrelation[0], 0.5 * std::exp(-1.0), 0.06);
}

TEST(SimTurbulence, AxesFollowTheMeanWind) {
    // Wind blowing towards the east: u is east, v (its right) south, w down.
    const Vec3 g = sim::DrydenTurbulence::to_ned(Vec3(1, 2, 3), Vec3(0, 5, 0));
    EXPECT_NEAR(g.x(), -2.0, 1e-12);
    EXPECT_NEAR(g.y(), 1.0, 1e-12);
    EXPECT_NEAR(g.z(), 3.0, 1e-12);
    // No mean wind: u is north.
    const Vec3 h = sim::DrydenTurbulence::to_ned(Vec3(1, 2, 3), Vec3::Zero());
    EXPECT_NEAR(h.x(), 1.0, 1e-12);
    EXPECT_NEAR(h.y(), 2.0, 1e-12);
}

// In the simulation the gust is added to the mean wind the drag acts against; without
// SIM_WIND_TURB the wind is the mean exactly.
TEST(SimTurbulence, TheSimulationsDragSeesTheMeanWindPlusTheGust) {
    sim::SimConfig c;
    c.wind.speed_m_s = 5.0;
    c.wind.direction_deg = 270.0;
    sim::SimConfig turbulent = c;
    turbulent.wind.turbulence_w20_m_s = 7.7;
    sim::Simulation calm(c, 1), gusty(turbulent, 1);
    for (int i = 0; i < 100; ++i) {
        calm.step();
        gusty.step();
    }
    const Vec3 mean = c.wind.velocity_ned();
    EXPECT_EQ(calm.quadrotor().wind(), mean);
    EXPECT_EQ(calm.gust_ned(), Vec3::Zero());
    EXPECT_GT(gusty.gust_ned().norm(), 0.0);
    EXPECT_EQ(gusty.quadrotor().wind(), mean + gusty.gust_ned());
}

}  // namespace
