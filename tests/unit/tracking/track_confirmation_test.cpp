#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "firmware/modules/tracking/track_confirmation.hpp"

using tracking::TrackConfirmation;

namespace {
constexpr uint64_t kFrameUs = 500000;  // the 2 Hz camera
}  // namespace

// Seen in every frame, the track confirms at its sixth detection (2.5 s after the first) and not
// before; a missed frame (1 s between detections) carries the run on, two (1.5 s, past
// TRK_CONF_GAP's 1.2 s) begin it again, so five more are needed after the gap. Confirmed, a
// detection after a long coast begins a new run and takes the confirmation away until that run
// is six long too.
TEST(TrackConfirmation, ConfirmsOnTheSixthDetectionInARun) {
    TrackConfirmation c;
    c.start(0);
    for (uint64_t k = 1; k < 5; ++k) {
        c.hit(k * kFrameUs, 1.f);
        EXPECT_FALSE(c.confirmed()) << k;
    }
    c.hit(5 * kFrameUs, 1.f);
    EXPECT_TRUE(c.confirmed());

    TrackConfirmation gaps;
    gaps.start(0);
    gaps.hit(2 * kFrameUs, 1.f);  // one missed frame: the run goes on
    EXPECT_EQ(gaps.run(), 2u);
    gaps.hit(5 * kFrameUs, 1.f);  // two missed: a new run
    EXPECT_EQ(gaps.run(), 1u);
    for (uint64_t k = 6; k < 10; ++k) gaps.hit(k * kFrameUs, 1.f);
    EXPECT_FALSE(gaps.confirmed());
    gaps.hit(10 * kFrameUs, 1.f);
    EXPECT_TRUE(gaps.confirmed());
    gaps.hit(100 * kFrameUs, 1.f);  // a detection after a long coast: a new run to earn it again
    EXPECT_FALSE(gaps.confirmed());
    for (uint64_t k = 101; k < 105; ++k) gaps.hit(k * kFrameUs, 1.f);
    EXPECT_FALSE(gaps.confirmed());
    gaps.hit(105 * kFrameUs, 1.f);
    EXPECT_TRUE(gaps.confirmed());
    gaps.start(106 * kFrameUs);  // a new track
    EXPECT_FALSE(gaps.confirmed());
}

// A run is not enough on a track younger than TRK_CONF_AGE (a 10 Hz camera's six in 0.5 s) or
// with its horizontal position variance over TRK_CONF_VAR.
TEST(TrackConfirmation, NeedsTheAgeAndASmallEnoughVariance) {
    TrackConfirmation fast;
    fast.start(0);
    for (uint64_t k = 1; k <= 9; ++k) fast.hit(k * 100000, 1.f);
    EXPECT_FALSE(fast.confirmed());  // 0.9 s old
    fast.hit(1000000, 1.f);
    EXPECT_TRUE(fast.confirmed());

    TrackConfirmation wide;
    wide.start(0);
    for (uint64_t k = 1; k <= 10; ++k) wide.hit(k * kFrameUs, 30.f);
    EXPECT_FALSE(wide.confirmed());
    wide.hit(11 * kFrameUs, 20.f);
    EXPECT_TRUE(wide.confirmed());
}

// Stray detections in 10 % of the 2 Hz frames (SIM_CAM_FALSE 0.1), every one of them taken by the
// track (the worst case: a young coasted track's gate lets them all in), confirm at the rate
// derived in TRK_CONF_HITS's comment, 0.1 * 0.9^2 * (1 - 0.9^2)^5 per frame (a run begins after
// two empty frames and goes on while the next detection comes within two): over 4e6 frames about
// 80, inside four Poisson standard deviations. A confirmed track is replaced by a new one at the
// next detection, so each run of six counts once. One flight (20 min: 2400 frames) expects 0.05.
TEST(TrackConfirmation, StrayDetectionsConfirmAtTheDerivedRate) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    TrackConfirmation c;
    bool have = false;
    int confirmations = 0;
    constexpr int kFrames = 4000000;
    for (int k = 0; k < kFrames; ++k) {
        if (u(rng) >= 0.1f) continue;
        const uint64_t t = static_cast<uint64_t>(k) * kFrameUs;
        if (!have || c.confirmed()) {
            c.start(t);
            have = true;
        } else {
            c.hit(t, 1.f);
            if (c.confirmed()) ++confirmations;
        }
    }
    const double expected = kFrames * 0.1 * 0.81 * std::pow(1.0 - 0.81, 5);
    EXPECT_NEAR(confirmations, expected, 4.0 * std::sqrt(expected));
}
