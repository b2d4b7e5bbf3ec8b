#include "sim_host/world/rng.hpp"

#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

namespace {

TEST(SimRng, SameSeedSameSequenceDifferentSeedDiffers) {
    sim::Rng a(42), b(42), c(43);
    int differ = 0;
    for (int i = 0; i < 1000; ++i) {
        const double x = a.gaussian();
        EXPECT_EQ(x, b.gaussian());
        differ += x != c.gaussian();
    }
    EXPECT_GT(differ, 990);
}

TEST(SimRng, UniformUsesTopBitsOfTheStandardEngine) {
    // std::mt19937_64 is fully specified by the standard (its 10000th output is fixed), so the
    // uniform draw can be checked against the engine independently.
    std::mt19937_64 reference(7);
    sim::Rng rng(7);
    for (int i = 0; i < 100; ++i) {
        const uint64_t raw = reference();
        EXPECT_EQ(rng.uniform01(), static_cast<double>(raw >> 11) / 9007199254740992.0);
    }
    std::mt19937_64 standard;
    standard.discard(9999);
    EXPECT_EQ(standard(), 9981545732273789042ull);
}

TEST(SimRng, UniformRangeAndMoments) {
    sim::Rng rng(1);
    constexpr int kN = 200000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < kN; ++i) {
        const double x = rng.uniform(-2.0, 4.0);
        ASSERT_GE(x, -2.0);
        ASSERT_LT(x, 4.0);
        sum += x;
        sum2 += x * x;
    }
    const double mean = sum / kN;
    const double var = sum2 / kN - mean * mean;
    EXPECT_NEAR(mean, 1.0, 0.02);         // (a+b)/2
    EXPECT_NEAR(var, 36.0 / 12.0, 0.03);  // (b-a)^2/12
}

TEST(SimRng, GaussianMomentsAndTail) {
    sim::Rng rng(2);
    constexpr int kN = 200000;
    double sum = 0, sum2 = 0, sum4 = 0;
    int beyond_2sigma = 0;
    for (int i = 0; i < kN; ++i) {
        const double x = rng.gaussian(3.0, 0.5);
        const double z = (x - 3.0) / 0.5;
        sum += z;
        sum2 += z * z;
        sum4 += z * z * z * z;
        beyond_2sigma += std::fabs(z) > 2.0;
    }
    EXPECT_NEAR(sum / kN, 0.0, 0.01);
    EXPECT_NEAR(sum2 / kN, 1.0, 0.015);
    EXPECT_NEAR(sum4 / kN, 3.0, 0.1);  // kurtosis of a normal law
    // P(|z| > 2) = 0.0455 for a normal law.
    EXPECT_NEAR(static_cast<double>(beyond_2sigma) / kN, 0.0455, 0.002);
}

}  // namespace
