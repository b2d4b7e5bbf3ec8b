#include "firmware/modules/sonar_landing/edge_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <random>

#include "firmware/modules/sonar_landing/pass_planner.hpp"

using namespace sonar_landing;

namespace {

// A scene: a pad of known centre and half side; passes cross it along north or east, each edge
// crossing seen with Gaussian noise. Returns the estimator after them.
struct Scene {
    Eigen::Vector2f centre;
    float half = 1.f;
};

void cross(EdgeEstimator& e, const Scene& s, int axis, float sigma, std::mt19937& rng) {
    std::normal_distribution<float> noise(0.f, sigma);
    e.add_edge(axis, -1.f, s.centre(axis) - s.half + noise(rng), sigma);
    e.add_edge(axis, 1.f, s.centre(axis) + s.half + noise(rng), sigma);
}

}  // namespace

// Known edges, exact crossings: the centre and the side come out exactly.
TEST(EdgeEstimator, ExactEdgesGiveCentreAndSide) {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(0.f, 100.f), 1.5f, 1.f, 0.2f);
    e.add_edge(0, -1.f, 0.3f - 0.9f, 1e-3f);
    e.add_edge(0, 1.f, 0.3f + 0.9f, 1e-3f);
    e.add_edge(1, -1.f, 100.6f - 0.9f, 1e-3f);
    e.add_edge(1, 1.f, 100.6f + 0.9f, 1e-3f);
    EXPECT_NEAR(e.centre().x(), 0.3f, 2e-3f);
    EXPECT_NEAR(e.centre().y(), 100.6f, 2e-3f);
    EXPECT_NEAR(e.half_side(), 0.9f, 2e-3f);
    EXPECT_LT(e.centre_sigma(), 2e-3f);
    EXPECT_EQ(e.edges_fused(), 4u);
}

// Once the side is known, one edge alone places the centre along its axis.
TEST(EdgeEstimator, OneEdgePlacesTheCentreOnceTheSideIsKnown) {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(0.f, 0.f), 2.f, 1.f, 0.005f);
    e.add_edge(1, -1.f, 0.5f - 1.f, 0.01f);
    EXPECT_NEAR(e.centre().y(), 0.5f, 0.02f);
    EXPECT_LT(e.centre_sigma(1), 0.015f);
    EXPECT_GT(e.centre_sigma(0), 1.9f);  // nothing learnt along north
}

// Monte Carlo of scenes with noisy steps: the centre's error against its reported covariance.
// Mean NEES of the 2-dof centre over 2000 scenes in the 99 % band of chi2(4000)/2000, and the
// error within 2.45 sigma (chi2 2 dof, 95 %) in 95 % of the scenes, within 1 percentage point.
TEST(EdgeEstimator, CentreWithinItsReportedUncertaintyOverScenes) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> place(-10.f, 10.f), side(0.9f, 1.1f);
    std::uniform_int_distribution<int> passes(1, 4);
    const int scenes = 2000;
    double nees_sum = 0;
    int inside = 0;
    for (int k = 0; k < scenes; ++k) {
        Scene s{Eigen::Vector2f(place(rng), place(rng)), 0.f};
        // The prior must hold the truth as it claims: draw the side from it.
        std::normal_distribution<float> prior_side(1.f, 0.05f);
        s.half = prior_side(rng);
        EdgeEstimator e;
        // A prior centre as wide as the region; the truth is one draw from it.
        std::normal_distribution<float> prior(0.f, 3.f);
        e.reset(s.centre + Eigen::Vector2f(prior(rng), prior(rng)), 3.f, 1.f, 0.05f);
        const float sigma = 0.02f + 0.03f * static_cast<float>(k % 3);
        const int north = passes(rng), east = passes(rng);
        for (int i = 0; i < north; ++i) cross(e, s, 0, sigma, rng);
        for (int i = 0; i < east; ++i) cross(e, s, 1, sigma, rng);
        const Eigen::Vector2f err = e.centre() - s.centre;
        const float nees = err.dot(e.centre_covariance().inverse() * err);
        nees_sum += nees;
        if (nees <= 5.991f) ++inside;
    }
    const double mean = nees_sum / scenes;
    EXPECT_GT(mean, 1.88);  // chi2inv(0.005, 4000) / 2000
    EXPECT_LT(mean, 2.12);  // chi2inv(0.995, 4000) / 2000
    EXPECT_NEAR(static_cast<double>(inside) / scenes, 0.95, 0.012);
}

// A midpoint (a chord across a corner of the pad) informs the centre, never the side.
TEST(EdgeEstimator, MidpointLeavesTheSideAlone) {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(0.f, 0.f), 1.f, 1.f, 0.1f);
    e.add_midpoint(0, 0.4f, 0.01f);
    EXPECT_NEAR(e.centre().x(), 0.4f, 0.01f);
    EXPECT_FLOAT_EQ(e.half_side(), 1.f);
    EXPECT_NEAR(e.half_side_sigma(), 0.1f, 1e-6f);
}

// The prediction the planner uses is what fusing the chord then gives.
TEST(EdgeEstimator, PredictedSigmaMatchesTheUpdate) {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(0.f, 0.f), 1.f, 1.f, 0.1f);
    e.add_midpoint(0, 0.1f, 0.02f);
    const float predicted = e.predicted_sigma_after_chord(1, 0.03f);
    e.add_edge(1, -1.f, -1.f, 0.03f);
    e.add_edge(1, 1.f, 1.f, 0.03f);
    EXPECT_NEAR(e.centre_sigma(), predicted, 1e-6f);
}

// After a chord along north the centre is known along north only: the planner asks for a pass
// along east, and once that is flown it says descend.
TEST(PassPlanner, SceneThatNeedsOneMorePass) {
    std::mt19937 rng(5);
    const Scene s{Eigen::Vector2f(1.2f, 99.4f), 1.f};
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(0.f, 100.f), 2.f, 1.f, 0.1f);
    cross(e, s, 0, 0.02f, rng);
    EXPECT_EQ(plan_next_pass(e, 0.02f, 0.03f), 1);
    cross(e, s, 1, 0.02f, rng);
    EXPECT_EQ(plan_next_pass(e, 0.02f, 0.03f), -1);
    EXPECT_LT((e.centre() - s.centre).norm(), 0.1f);
    // A tighter goal needs more: the planner picks the worse axis each time, and gets there.
    int extra = 0;
    for (int axis = plan_next_pass(e, 0.02f, 0.008f); axis >= 0 && extra < 20; axis = plan_next_pass(e, 0.02f, 0.008f)) {
        const float before = e.centre_sigma(axis);
        EXPECT_GE(before + 1e-6f, e.centre_sigma(1 - axis));
        cross(e, s, axis, 0.02f, rng);
        ++extra;
    }
    EXPECT_GT(extra, 0);
    EXPECT_LT(extra, 20);
    EXPECT_LE(e.centre_sigma(), 0.008f);
}

// The chord's distance from the estimate, by hand: centre (0, 0) sigma 0.1, half side 1 sigma
// 0.05; a chord along north with edges at -1.2 (sigma 0.03) and 0.8 (0.04). Predicted -1 and 1,
// innovations y = (-0.2, -0.2); S11 = 0.01 + 0.0025 + 0.0009 = 0.0134, S22 = 0.0141,
// S12 = 0.01 - 0.0025 = 0.0075, det = 1.3269e-4; d2 = 0.04 (S22 - 2 S12 + S11) / det = 3.768.
// Its midpoint 0.2 off with sigma 0.03: 0.04 / (0.01 + 0.0009) = 3.670.
TEST(EdgeEstimator, ChordAndMidpointDistancesByHand) {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(0.f, 0.f), 0.1f, 1.f, 0.05f);
    EXPECT_NEAR(e.chord_distance2(0, -1.2f, 0.03f, 0.8f, 0.04f), 3.768f, 2e-3f);
    EXPECT_NEAR(e.midpoint_distance2(0, 0.2f, 0.03f), 3.670f, 2e-3f);
    // Along east it is the same by symmetry; the estimate itself is at distance 0.
    EXPECT_NEAR(e.chord_distance2(1, -1.2f, 0.03f, 0.8f, 0.04f), 3.768f, 2e-3f);
    EXPECT_FLOAT_EQ(e.chord_distance2(0, -1.f, 0.03f, 1.f, 0.03f), 0.f);
}

// Over scenes drawn from the estimate's own belief (a prior, then some chords), a true chord's
// distance is chi-square with 2 degrees of freedom: its mean over 4000 scenes within the 99 %
// band of chi2(8000) / 4000 (Wilson-Hilferty: 1.919 .. 2.082), and past the gate (18.42, 1e-4)
// in at most 3 (Poisson of mean 0.4: P(4 or more) = 8e-4). A midpoint's is chi-square with 1.
TEST(EdgeEstimator, TrueChordsAreChiSquareAgainstTheEstimate) {
    std::mt19937 rng(29);
    std::uniform_real_distribution<float> place(-10.f, 10.f), spread(0.02f, 1.f);
    std::uniform_int_distribution<int> passes(0, 2), axis_of(0, 1);
    const int scenes = 4000;
    double chord_sum = 0, mid_sum = 0;
    int gated = 0;
    for (int k = 0; k < scenes; ++k) {
        const float prior = spread(rng), side_sigma = 0.02f + 0.1f * spread(rng);
        std::normal_distribution<float> centre_draw(0.f, prior), side_draw(1.f, side_sigma);
        const Eigen::Vector2f guess(place(rng), place(rng));
        Scene s{guess + Eigen::Vector2f(centre_draw(rng), centre_draw(rng)), side_draw(rng)};
        EdgeEstimator e;
        e.reset(guess, prior, 1.f, side_sigma);
        const float sigma = 0.02f + 0.03f * static_cast<float>(k % 3);
        for (int i = passes(rng); i > 0; --i) cross(e, s, axis_of(rng), sigma, rng);
        std::normal_distribution<float> noise(0.f, sigma);
        const int axis = axis_of(rng);
        const float d2 = e.chord_distance2(axis, s.centre(axis) - s.half + noise(rng), sigma,
                                           s.centre(axis) + s.half + noise(rng), sigma);
        chord_sum += d2;
        if (d2 > 18.42f) ++gated;
        mid_sum += e.midpoint_distance2(axis, s.centre(axis) + noise(rng), sigma);
    }
    EXPECT_GT(chord_sum / scenes, 1.919);
    EXPECT_LT(chord_sum / scenes, 2.082);
    EXPECT_LE(gated, 3);
    // chi2(4000) / 4000, 99 %: 0.943 .. 1.058.
    EXPECT_GT(mid_sum / scenes, 0.943);
    EXPECT_LT(mid_sum / scenes, 1.058);
}

// #17, 3 m region, 0.05-0.3 m tops in wind, seed 43, once north chords were midpoints only: after
// one east chord (a sharp east edge, a west one of 0.3 m) the east is known to 0.12 m through a
// side known to 0.12 m, and north chords' midpoints put the north within 0.05 m. A full north
// chord would pin the side, and with it the east: the planner chose north for every pass left,
// each a midpoint that says nothing of the side, the east never flown again, and the
// measurement ran out of passes twice (landed on the ground). Told north gives a midpoint, it
// flies east.
TEST(PassPlanner, AnAxisThatGivesItsMidpointOnlyIsPlannedAsOne) {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(-0.49f, 100.17f), 0.18f, 1.f, 0.2f);
    e.add_midpoint(0, -0.49f, 0.05f);
    e.add_edge(1, -1.f, 97.816f, 0.308f);
    e.add_edge(1, 1.f, 99.579f, 0.036f);
    ASSERT_GT(e.centre_sigma(1), 0.1f);
    EXPECT_EQ(plan_next_pass(e, 0.037f, 0.03f), 0);
    const bool north_midpoint[2] = {true, false};
    EXPECT_EQ(plan_next_pass(e, 0.037f, 0.03f, north_midpoint), 1);
    // Its prediction is what fusing that midpoint gives.
    const float predicted = e.predicted_sigma_after_midpoint(0, 0.026f);
    e.add_midpoint(0, -0.49f, 0.026f);
    EXPECT_NEAR(e.centre_sigma(), predicted, 1e-6f);
}

// #17, 3 m region, 0.05-0.3 m tops in wind, seed 158: the search's chord (its midpoint 0.736 m,
// sigma 0.079), a full east chord (97.553 and 99.568 m, 0.038 each) and a full north chord flown
// south (1.689 m, 0.038; its far edge -0.414 m, 0.070) left the centre north at 0.032 m against
// the goal of 0.03, and a fourth pass was flown (5.8 s). The way back to the centre crosses that
// far edge again (side -1): one more edge of 0.070 m brings it within the goal, the prediction
// what fusing it gives, whatever its value.
TEST(EdgeEstimator, TheWayBacksEdgeWouldSettleSeed158) {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(0.736f, 99.944f), 1.845f, 1.f, 0.04f);
    e.add_midpoint(0, 0.736f, 0.079f);
    e.add_edge(1, -1.f, 97.553f, 0.038f);
    e.add_edge(1, 1.f, 99.568f, 0.038f);
    e.add_edge(0, 1.f, 1.689f, 0.038f);
    e.add_edge(0, -1.f, -0.414f, 0.070f);
    EXPECT_NEAR(e.centre_sigma(0), 0.032f, 0.0005f);
    EXPECT_GE(plan_next_pass(e, 0.038f, 0.03f), 0);  // a pass more, as flown
    const float predicted = e.predicted_sigma_after_edge(0, -1.f, 0.070f);
    EXPECT_LE(predicted, 0.03f);
    EdgeEstimator after = e;
    after.add_edge(0, -1.f, -0.2f, 0.070f);
    EXPECT_NEAR(after.centre_sigma(), predicted, 1e-6f);
}
