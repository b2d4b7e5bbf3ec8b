#include "firmware/modules/sonar_landing/fall_odds.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sonar_landing;

namespace {
// The steps the detector read on a 6 cm top between its rise and its fall, 20 m, 0.05-0.3 m in
// a 5 m/s wind, seed 43, the second chord (flown east at 1.5 m/s, 21 readings): the height
// estimate wandered 2.6 cm over the pass while the vehicle moved 6 mm, and the steps sank
// towards the "off" threshold (3/8 of 5 cm); the fall came 0.28 m before the top's east edge.
constexpr float kSteps[] = {0.0116f, 0.0458f, 0.0255f, 0.0124f, 0.0269f, 0.0458f, 0.0126f,
                            0.0245f, 0.0303f, 0.0208f, 0.0378f, 0.0221f, 0.0241f, -0.0013f,
                            0.0239f, -0.0049f, 0.0403f, 0.0194f, 0.0370f, 0.0407f, 0.0157f};
constexpr float kOff = 0.375f * 0.05f;
}  // namespace

// That fall's doubt, by hand: mean 0.02433 m, sd 0.01363 m (the readings' own), so z = (0.02433
// - 0.01875) / 0.01363 = 0.410 and 0.12 (3 - 0.410) = 0.311 m: the 0.28 m it was early is within
// one sigma, where the sharp edge's 0.038 m alone put it 7 sigma off.
TEST(FallOdds, SeedFortyThreesEarlyFallIsCovered) {
    float sum = 0.f, sum2 = 0.f;
    for (float s : kSteps) {
        sum += s;
        sum2 += s * s;
    }
    const float n = static_cast<float>(sizeof(kSteps) / sizeof(kSteps[0]));
    const float mean = sum / n;
    const float sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(mean, 0.02433f, 1e-4f);
    EXPECT_NEAR(sd, 0.01363f, 1e-4f);
    const float doubt = premature_fall_sigma(mean, sd, kOff, 1.72f);
    EXPECT_NEAR(doubt, 0.311f, 2e-3f);
    const float sigma = std::sqrt(0.038f * 0.038f + doubt * doubt);
    EXPECT_LT(0.28f / sigma, 1.f);
}

// A top clear of the threshold by three of its sds or more keeps the sharp edge's sigma (the
// default heights' falls, and every tall top's); under that the doubt grows by 0.12 m a sd, at
// most 0.45 m, and never past a uniform error over the chord (0.3 m flown: 0.3 / sqrt 3).
TEST(FallOdds, GrowsAsTheMarginShrinksAndIsBounded) {
    EXPECT_FLOAT_EQ(premature_fall_sigma(0.05f, 0.01f, 0.02f, 2.f), 0.f);       // z = 3
    EXPECT_FLOAT_EQ(premature_fall_sigma(0.50f, 0.01f, 0.30f, 2.f), 0.f);       // a tall top
    EXPECT_NEAR(premature_fall_sigma(0.04f, 0.01f, 0.02f, 2.f), 0.12f, 1e-5f);  // z = 2
    EXPECT_NEAR(premature_fall_sigma(0.03f, 0.01f, 0.02f, 2.f), 0.24f, 1e-5f);  // z = 1
    EXPECT_NEAR(premature_fall_sigma(0.01f, 0.01f, 0.02f, 2.f), 0.45f, 1e-5f);  // z = -1: capped
    EXPECT_NEAR(premature_fall_sigma(0.01f, 0.01f, 0.02f, 0.3f), 0.3f / std::sqrt(3.f), 1e-5f);
    // Nothing to judge by: no doubt.
    EXPECT_FLOAT_EQ(premature_fall_sigma(0.03f, 0.f, 0.02f, 2.f), 0.f);
    EXPECT_FLOAT_EQ(premature_fall_sigma(0.03f, 0.01f, 0.02f, 0.f), 0.f);
}
