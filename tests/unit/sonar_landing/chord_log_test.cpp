#include "firmware/modules/sonar_landing/chord_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sonar_landing;

namespace {

// The controller's prior after the search's rising edge: centre within the reach (2 m), the
// pad's half side 1 m, 10 % of the pad.
constexpr float kTrueNorth = 0.6f, kTrueEast = 101.4f, kHalf = 1.f, kSigma = 0.036f;

void reset_both(EdgeEstimator& e, ChordLog& log) {
    e.reset(Eigen::Vector2f(0.5f, 101.f), 2.f, 1.f, 0.2f);
    log.reset(Eigen::Vector2f(0.5f, 101.f), 2.f, 1.f, 0.2f);
}

ChordVerdict edges(float low, float high, float low_sigma = kSigma, float high_sigma = kSigma) {
    ChordVerdict v;
    v.use = ChordUse::Edges;
    v.form = ChordUse::Edges;
    v.low = low;
    v.high = high;
    v.low_sigma = low_sigma;
    v.high_sigma = high_sigma;
    return v;
}

// What the controller does with a chord: gated against the estimate, fused if it passes, logged
// either way, then judged again against all the others.
void feed(EdgeEstimator& e, ChordLog& log, int axis, ChordVerdict v) {
    const bool pass = e.chord_distance2(axis, v.low, v.low_sigma, v.high, v.high_sigma) <= kChordGate2;
    v.use = pass ? ChordUse::Edges : ChordUse::Refused;
    if (pass) {
        e.add_edge(axis, -1.f, v.low, v.low_sigma);
        e.add_edge(axis, 1.f, v.high, v.high_sigma);
    }
    log.add(axis, v, pass);
    log.refit(&e);
}

}  // namespace

// #17, 3 m region, 0.05-0.3 m tops in wind, seed 83 (0.36 m off, sigma 0.034): the first chord
// across east had its far edge 0.42 m late with the sigma of a sharp edge (0.036), and fused
// first it set the side to 1.2 m; the four right chords after it were refused by the gate
// against that estimate, and the vehicle landed where the wrong one said. Here the same
// sequence: the search's north chord (its midpoint), the wrong east chord, then three right east
// chords (within 2 cm of the truth). Gated one by one, the right ones are refused; judged against all the others, the
// wrong one is dropped at the third (two against one), and the centre is the truth's within
// 3 sigma.
TEST(ChordLog, AWrongChordFusedFirstIsOutvoted) {
    EdgeEstimator e;
    ChordLog log;
    reset_both(e, log);
    // The search's chord: its midpoint only (the side not measured).
    ChordVerdict search;
    search.use = search.form = ChordUse::Midpoint;
    search.midpoint = kTrueNorth + 0.02f;
    search.midpoint_sigma = 0.088f;
    e.add_midpoint(0, search.midpoint, search.midpoint_sigma);
    log.add(0, search, true);
    feed(e, log, 1, edges(kTrueEast - kHalf + 0.01f, kTrueEast + kHalf + 0.42f));
    EXPECT_EQ(log.dropped(), 0u);
    // The gate alone: the first right chord is refused (its squared distance far past 18.42).
    const ChordVerdict right = edges(kTrueEast - kHalf - 0.01f, kTrueEast + kHalf + 0.02f);
    EXPECT_GT(e.chord_distance2(1, right.low, right.low_sigma, right.high, right.high_sigma), kChordGate2);
    feed(e, log, 1, right);
    feed(e, log, 1, edges(kTrueEast - kHalf + 0.02f, kTrueEast + kHalf - 0.01f));
    EXPECT_EQ(log.dropped(), 1u);
    EXPECT_FALSE(log.fused(1));
    EXPECT_TRUE(log.fused(2));
    EXPECT_TRUE(log.fused(3));
    feed(e, log, 1, edges(kTrueEast - kHalf, kTrueEast + kHalf + 0.01f));
    EXPECT_EQ(log.dropped(), 1u);
    EXPECT_LT(std::fabs(e.centre().y() - kTrueEast), 3.f * e.centre_sigma(1));
    EXPECT_LT(std::fabs(e.centre().x() - kTrueNorth), 3.f * e.centre_sigma(0));
    EXPECT_LT(std::fabs(e.half_side() - kHalf), 3.f * e.half_side_sigma());
}

// One chord against one says nothing of which is right: the second, refused by the gate, stays
// refused and the estimate is the first's.
TEST(ChordLog, OneAgainstOneIsLeftAsGated) {
    EdgeEstimator e;
    ChordLog log;
    reset_both(e, log);
    feed(e, log, 1, edges(kTrueEast - kHalf, kTrueEast + kHalf));
    const Eigen::Vector2f before = e.centre();
    feed(e, log, 1, edges(kTrueEast - kHalf + 0.5f, kTrueEast + kHalf + 0.5f));
    EXPECT_FALSE(log.fused(1));
    EXPECT_EQ(e.centre(), before);
    EXPECT_EQ(log.dropped(), 0u);
}

// Chords that all agree (the edges' Gaussian noise at their own sigma): over 2000 scenes of six
// chords, alternating axes, a right chord is dropped about as often as the gate's 1e-4 per
// judgement allows (several judgements per chord: 1 of these 12000 chords), and when nothing
// is dropped the estimate is the sequential filter's to float rounding.
TEST(ChordLog, ChordsThatAgreeAreKept) {
    std::mt19937 rng(3);
    std::normal_distribution<float> noise(0.f, kSigma);
    uint32_t dropped = 0;
    for (int scene = 0; scene < 2000; ++scene) {
        EdgeEstimator e, sequential;
        ChordLog log;
        reset_both(e, log);
        sequential.reset(Eigen::Vector2f(0.5f, 101.f), 2.f, 1.f, 0.2f);
        for (int k = 0; k < 6; ++k) {
            const int axis = k % 2;
            const float c = axis == 0 ? kTrueNorth : kTrueEast;
            const ChordVerdict v = edges(c - kHalf + noise(rng), c + kHalf + noise(rng));
            feed(e, log, axis, v);
            sequential.add_edge(axis, -1.f, v.low, v.low_sigma);
            sequential.add_edge(axis, 1.f, v.high, v.high_sigma);
        }
        dropped += log.dropped();
        if (log.dropped() == 0) {
            EXPECT_NEAR(e.centre().x(), sequential.centre().x(), 1e-4f);
            EXPECT_NEAR(e.centre().y(), sequential.centre().y(), 1e-3f);
        }
    }
    EXPECT_LE(dropped, 12u);
}
