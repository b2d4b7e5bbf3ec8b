// Sonar faults: dropouts and spikes at their rates (binomial bands), stuck readings constant.
#include <cmath>

#include <gtest/gtest.h>

#include "sim_host/world/sonar_model.hpp"
#include "sim_host/world/world.hpp"

namespace {

using sim::Vec3;

// A level vehicle whose sonar apex is h above the flat ground.
sim::VehicleState at_height(const sim::SonarConfig& c, double h) {
    sim::VehicleState s;
    s.position_ned = Vec3(0, 0, -h) - c.mount_frd_m;
    return s;
}

struct Counts {
    long readings = 0, invalid = 0, short_of_truth = 0;
    double spike_sum = 0;
};

// n readings at 3 m over the ground, noise-free (anything off the truth is a fault's doing).
Counts read(const sim::SonarConfig& c, long n) {
    sim::World world{sim::WorldConfig{}};
    sim::Rng rng(5);
    sim::SonarModel sonar(c, rng);
    sonar.add_target(world.ground());
    Counts k;
    hal::RangeSample s;
    const uint64_t period = 50000;
    for (long i = 0; i < n; ++i) {
        if (!sonar.step(static_cast<uint64_t>(i) * period, at_height(c, 3.0), s)) continue;
        ++k.readings;
        if (!s.valid) {
            ++k.invalid;
        } else if (s.distance_m < 3.0f - 1e-5f) {
            ++k.short_of_truth;
            k.spike_sum += s.distance_m;
            EXPECT_GE(s.distance_m, static_cast<float>(c.min_range_m));
        }
    }
    return k;
}

// Within four binomial standard deviations of n p.
void expect_sonar_binomial(long hits, long n, double p) {
    const double sigma = std::sqrt(static_cast<double>(n) * p * (1 - p));
    EXPECT_NEAR(static_cast<double>(hits), static_cast<double>(n) * p, 4 * sigma) << hits << " of " << n;
}

TEST(SimSonarFaults, DropoutsComeAtTheirRate) {
    sim::SonarConfig c;
    c.noise_m = 0;
    c.faults.dropout_rate = 0.2;
    const Counts k = read(c, 5000);
    ASSERT_EQ(k.readings, 5000);
    expect_sonar_binomial(k.invalid, k.readings, 0.2);
    EXPECT_EQ(k.short_of_truth, 0);
}

// Spikes at 10 %, uniform between the minimum range (0.02 m) and the truth (3 m): their mean is
// within four standard errors of 1.51 m.
TEST(SimSonarFaults, SpikesAreShortAtTheirRateAndUniformBelowTheTruth) {
    sim::SonarConfig c;
    c.noise_m = 0;
    c.faults.spike_rate = 0.1;
    const Counts k = read(c, 10000);
    expect_sonar_binomial(k.short_of_truth, k.readings, 0.1);
    EXPECT_EQ(k.invalid, 0);
    const double mean = k.spike_sum / static_cast<double>(k.short_of_truth);
    const double se = (3.0 - 0.02) / std::sqrt(12.0 * static_cast<double>(k.short_of_truth));
    EXPECT_NEAR(mean, 0.5 * (0.02 + 3.0), 4 * se);
}

// Climbing 1 cm per reading, the sonar stuck from 1.02 s to 2.02 s repeats the reading of
// 1.0 s (the one before the window), then reads the truth again.
TEST(SimSonarFaults, StuckRepeatsTheLastReadingForTheWindow) {
    sim::World world{sim::WorldConfig{}};
    sim::Rng rng(5);
    sim::SonarConfig c;
    c.noise_m = 0;
    c.faults.stuck = {1.02, 1.0};
    sim::SonarModel sonar(c, rng);
    sonar.add_target(world.ground());
    hal::RangeSample s;
    for (int i = 0; i <= 60; ++i) {
        const double h = 1.0 + 0.01 * i;
        const uint64_t now = static_cast<uint64_t>(i) * 50000;
        ASSERT_TRUE(sonar.step(now, at_height(c, h), s));
        ASSERT_TRUE(s.valid);
        EXPECT_EQ(s.timestamp_us, now);
        const bool stuck = now >= 1020000 && now < 2020000;
        EXPECT_NEAR(s.distance_m, stuck ? 1.20 : h, 1e-6) << now;  // reading 20 is at 1.0 s, 1.20 m
    }
}

}  // namespace
