#include "firmware/modules/sonar_landing/chord_judge.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sonar_landing;

namespace {

// An estimate known along north to a few centimetres: centre (0.3, 100) sigma 0.02 on north,
// 0.5 on east, half side 1 sigma 0.02.
EdgeEstimator known_north() {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(0.3f, 100.f), 0.5f, 1.f, 0.02f);
    e.add_midpoint(0, 0.3f, 0.02f);
    return e;
}

// A pass along north (flying +north) of a tall top, its track over the estimate's east.
Chord tall_chord(float near_edge, float far_edge) {
    Chord c;
    c.axis = 0;
    c.direction = 1.f;
    c.near_edge = near_edge;
    c.far_edge = far_edge;
    c.sampling_sigma = 0.036f;
    c.footprint_m = 0.9f;
    // The rim leads the axis by the footprint at the near edge and trails it at the far edge.
    c.raw_rise = near_edge - c.footprint_m;
    c.raw_fall = far_edge + c.footprint_m;
    c.cross = 100.f;
    return c;
}

}  // namespace

// A chord of the pad's side across its span: both edges, as measured.
TEST(ChordJudge, FullChordAcrossTheSpanGivesItsEdges) {
    const EdgeEstimator e = known_north();
    const ChordVerdict v = judge_chord(e, tall_chord(-0.68f, 1.29f));
    EXPECT_EQ(v.use, ChordUse::Edges);
    EXPECT_FLOAT_EQ(v.low, -0.68f);
    EXPECT_FLOAT_EQ(v.high, 1.29f);
    EXPECT_FLOAT_EQ(v.low_sigma, 0.036f);
    EXPECT_FLOAT_EQ(v.high_sigma, 0.036f);
    // Flown the other way, the near edge is the high one.
    Chord back = tall_chord(1.29f, -0.68f);
    back.direction = -1.f;
    back.raw_rise = 1.29f + 0.9f;
    back.raw_fall = -0.68f - 0.9f;
    EXPECT_EQ(judge_chord(e, back).use, ChordUse::Edges);
}

// The rim grazing the pad: the step seen for 0.2 m of travel, so the far edge line (raw fall
// minus the footprint) lies 1.6 m behind the near one. Sorted, that pair would pass for a full
// chord of half 0.8 (within 3 sigma of the side); signed it is -0.8: a midpoint only, its sigma
// grown by the shortfall, full_half - raw_half - 2 sigma = (1 + 0.9) - 0.1 - 0.072 = 1.728:
// sqrt(0.5 * 0.036^2 + 1.728^2) = 1.7282, and so wide that the gate lets it through.
TEST(ChordJudge, FarEdgeBehindTheNearOneIsNoFullChord) {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(0.f, 100.f), 2.f, 1.f, 0.2f);
    e.add_midpoint(1, 100.f, 0.05f);  // the track runs across the pad's span
    Chord c = tall_chord(0.8f, -0.8f);
    c.raw_rise = -0.1f;
    c.raw_fall = 0.1f;
    const ChordVerdict v = judge_chord(e, c);
    EXPECT_EQ(v.use, ChordUse::Midpoint);
    EXPECT_FLOAT_EQ(v.midpoint, 0.f);
    EXPECT_NEAR(v.midpoint_sigma, 1.7282f, 1e-3f);
}

// Steps that were not the platform's, 4.9 m from an estimate known to 2 cm: refused. The pair
// (4.2, 6.2) against the predicted (-0.7, 1.3): both innovations y = 4.9 m. With the centre's
// variance p = 1 / (1 / 0.5^2 + 1 / 0.02^2) = 3.9936e-4, the side's q = 0.0004 and R = 0.036^2,
// S11 = S22 = p + q + R and S12 = p - q, so d2 = 2 y^2 / (S11 + S12) = 48.02 / (2 p + R) = 22924.
TEST(ChordJudge, ChordFarFromAKnownEstimateIsRefused) {
    const EdgeEstimator e = known_north();
    EXPECT_NEAR(e.chord_distance2(0, 4.2f, 0.036f, 6.2f, 0.036f), 22924.f, 5.f);
    EXPECT_EQ(judge_chord(e, tall_chord(4.2f, 6.2f)).use, ChordUse::Refused);
    // The same chord against an estimate that knows nothing yet (sigma 5 m) is news, not noise.
    EdgeEstimator unknown;
    unknown.reset(Eigen::Vector2f(0.3f, 100.f), 5.f, 1.f, 0.02f);
    unknown.add_midpoint(1, 100.f, 0.02f);
    EXPECT_EQ(judge_chord(unknown, tall_chord(4.2f, 6.2f)).use, ChordUse::Edges);
}

// The search's own chord is a midpoint whatever its length, and a midpoint far out is refused.
TEST(ChordJudge, FirstChordIsAMidpointAndGated) {
    const EdgeEstimator e = known_north();
    Chord c = tall_chord(-0.68f, 1.29f);
    c.first = true;
    const ChordVerdict v = judge_chord(e, c);
    EXPECT_EQ(v.use, ChordUse::Midpoint);
    EXPECT_FLOAT_EQ(v.midpoint, 0.305f);
    c = tall_chord(4.2f, 6.2f);
    c.first = true;
    EXPECT_EQ(judge_chord(e, c).use, ChordUse::Refused);
}

// #17, 20 m region, 0.05-0.3 m tops in wind, seed 8 (0.31 m off): the first chord across east
// had its far edge 0.57 m late with a sharp edge's sigma, and set the side to 1.264 m (sigma
// 0.026). Every north chord after it was 2 m long, the pad's own side, yet against that side it
// was "short": a midpoint only, which says nothing of the side, so nothing could show the east
// chord wrong. Against the configured side (1 m, sigma 0.2) it is a full chord: both edges,
// refused by the gate against the wrong estimate, and left to ChordLog to outvote.
TEST(ChordJudge, AChordOfThePadsOwnSideIsFullWhateverTheEstimateSays) {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(8.33f, 106.49f), 1.9f, 1.f, 0.2f);
    e.add_midpoint(0, 8.382f, 0.072f);
    e.add_edge(1, -1.f, 106.278f, 0.038f);
    e.add_edge(1, 1.f, 108.817f, 0.038f);
    ASSERT_NEAR(e.half_side(), 1.264f, 0.01f);
    Chord c;
    c.axis = 0;
    c.direction = -1.f;
    c.near_edge = 9.346f;
    c.far_edge = 7.302f;
    c.near_sigma = 0.038f;
    c.far_sigma = 0.049f;
    c.sampling_sigma = 0.036f;
    c.low_steps = true;
    c.raw_rise = 10.199f;
    c.raw_fall = 6.36f;
    c.cross = 107.841f;
    c.footprint_m = 0.9f;
    EXPECT_EQ(judge_chord(e, c).form, ChordUse::Midpoint);  // the side not configured: as before
    c.pad_half_m = 1.f;
    c.pad_half_sigma_m = 0.2f;
    const ChordVerdict v = judge_chord(e, c);
    EXPECT_EQ(v.form, ChordUse::Edges);
    EXPECT_EQ(v.use, ChordUse::Refused);
    EXPECT_FLOAT_EQ(v.low, 7.302f);
    EXPECT_FLOAT_EQ(v.high, 9.346f);
}

// #17, 20 m region, 0.05-0.3 m tops in wind, seed 43 (0.263 m off): the north chords of its 6 cm
// top, flown across the lean (east, 0.086), have both edges placed by the end of the cone's
// segment that sees the top, 0.6 m sideways of its rim: the continuous cone's, where the
// simulated sonar's rim rays are at 0 or 0.64 m. Every one came out 0.3-0.5 m short (this, the
// third, 1.70 m), passed for the pad's own side (within 3 sigma of 1 m) and set the side to
// 0.78 m. Sideways it is its midpoint only: (-3.247 - 4.948) / 2 = -4.0975 with the edges' noise
// halved, sqrt(0.5 * 0.5 * (0.094^2 + 0.160^2)) = 0.0928 m, the shortfall (0.15 m) within the
// reach the model gave each end.
TEST(ChordJudge, ALowTopsSidewaysChordIsItsMidpoint) {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(-4.039f, 90.541f), 0.13f, 1.f, 0.2f);
    Chord c;
    c.axis = 0;
    c.direction = -1.f;
    c.near_edge = -3.247f;
    c.far_edge = -4.948f;
    c.near_sigma = 0.094f;
    c.far_sigma = 0.160f;
    c.sampling_sigma = 0.036f;
    c.low_steps = true;
    c.raw_rise = -2.433f;
    c.raw_fall = -5.646f;
    c.cross = 90.809f;
    c.footprint_m = 0.9f;
    c.pad_half_m = 1.f;
    c.pad_half_sigma_m = 0.2f;
    c.across_m = 0.05f;  // edges at the rim, or along the lean: as before, both edges
    EXPECT_EQ(judge_chord(e, c).use, ChordUse::Edges);
    c.across_m = 0.6f;
    const ChordVerdict v = judge_chord(e, c);
    EXPECT_EQ(v.use, ChordUse::Midpoint);
    EXPECT_NEAR(v.midpoint, -4.0975f, 1e-4f);
    EXPECT_NEAR(v.midpoint_sigma, 0.0928f, 1e-4f);
    // A tall top's chord (thresholds of decimetres) is never judged so.
    c.low_steps = false;
    EXPECT_EQ(judge_chord(e, c).form, ChordUse::Edges);
}
