#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "firmware/modules/tracking/tracking_module.hpp"
#include "module_fixture.hpp"

using tracking::TrackingModule;

namespace {
struct TrackerTest : ::testing::Test, test_support::ModuleFixture {
    TrackingModule tracker{context()};
    void SetUp() override { ASSERT_TRUE(tracker.init()); }
    void tick() {
        clock.now += 1000000 / TrackingModule::kRateHz;
        tracker.update();
    }
    void detect(const Eigen::Vector3f& p, float var) {
        msg::TargetPositionNed m;
        m.timestamp_us = clock.now;
        for (int i = 0; i < 3; ++i) {
            m.position_m[i] = p(i);
            m.covariance_m2[4 * i] = var;
        }
        topics.target_position_ned.publish(m);
    }
};
}  // namespace

// Re-discretised once at start, then only when a TRK_SIG_* value moves by more than the
// tolerance: not on ticks, not on a rounding-level change, not on another parameter.
TEST_F(TrackerTest, RediscretisesOnlyOnRealNoiseChange) {
    EXPECT_EQ(tracker.discretisations(), 1u);
    for (int i = 0; i < 100; ++i) tick();
    EXPECT_EQ(tracker.discretisations(), 1u);
    const float vx = params.get_float(params.find("TRK_SIG_VX"));
    ASSERT_EQ(params.set("TRK_SIG_VX", std::nextafter(vx, 10.f)), core::ParamSetResult::Ok);
    tick();
    EXPECT_EQ(tracker.discretisations(), 1u);
    ASSERT_EQ(params.set("TRK_INIT_VAR_P", 50.f), core::ParamSetResult::Ok);
    tick();
    EXPECT_EQ(tracker.discretisations(), 1u);
    ASSERT_EQ(params.set("TRK_SIG_VX", 1.5f), core::ParamSetResult::Ok);
    tick();
    EXPECT_EQ(tracker.discretisations(), 2u);
    // The new Q is the one for the new noise: Q_vv = sigma^2 dt.
    EXPECT_NEAR(tracker.filter().q()(3, 3), 1.5f * 1.5f / TrackingModule::kRateHz, 1e-6f);
    for (int i = 0; i < 10; ++i) tick();
    EXPECT_EQ(tracker.discretisations(), 2u);
}

// End to end over the topics: detections at 2 Hz of a truck at 2 m/s, published estimate every
// tick; the velocity it never measures converges, bad detections are counted, not used.
TEST_F(TrackerTest, TracksMovingTargetOverTopics) {
    core::Subscription<msg::TargetPositionNedFiltered> sub(topics.target_position_ned_filtered);
    std::mt19937 rng(3);
    std::normal_distribution<float> n(0.f, 1.f);
    const Eigen::Vector3f v(0.f, 2.f, 0.f);
    Eigen::Vector3f p(0.f, -50.f, 0.f);
    uint32_t published = 0;
    for (int k = 0; k < 50 * 40; ++k) {
        p += v / TrackingModule::kRateHz;
        if (k % 25 == 0) detect(p + Eigen::Vector3f(n(rng), n(rng), 0.3f * n(rng)), 1.f);
        tick();
        if (sub.updated()) ++published;
        msg::TargetPositionNedFiltered m;
        sub.copy(m);
    }
    EXPECT_EQ(published, 50u * 40u);
    const msg::TargetPositionNedFiltered& est = sub.peek();
    EXPECT_TRUE(est.initialised);
    EXPECT_NEAR(est.velocity_m_s[1], 2.f, 0.3f);
    EXPECT_NEAR(est.position_m[1], p.y(), 1.0f);
    EXPECT_LT(est.var_position_m2[0], 1.5f);  // R is 1 m^2; it grows between detections
    EXPECT_EQ(est.corrections, 80u);
    detect(Eigen::Vector3f(NAN, 0.f, 0.f), 1.f);
    tick();
    EXPECT_EQ(sub.peek().rejected, 1u);
    EXPECT_EQ(sub.peek().corrections, 80u);
}

// A new track far from the truck takes the bed's height from TRK_BED_H (the ground it took off
// from): a detection 2 m too high (var 25 m^2 as TRK_INIT_VAR_P) starts the track at
// (25 * -1 + 0.01 * -3) / 25.01, within 1 mm of -1 m, with the variance 1 / (1/25 + 1/0.01) and
// no vertical velocity; TRK_BED_SD 0 starts it where the detection is.
TEST_F(TrackerTest, NewTrackTakesTheBedHeightPrior) {
    core::Subscription<msg::TargetPositionNedFiltered> sub(topics.target_position_ned_filtered);
    detect(Eigen::Vector3f(40.f, 30.f, -3.f), 25.f);
    tick();
    const msg::TargetPositionNedFiltered& m = sub.peek();
    ASSERT_TRUE(m.initialised);
    EXPECT_NEAR(m.position_m[2], (25.f * -1.f + 0.01f * -3.f) / 25.01f, 1e-3f);
    EXPECT_NEAR(m.var_position_m2[2], 1.f / (1.f / 25.f + 1.f / 0.01f), 1e-3f);
    EXPECT_NEAR(m.velocity_m_s[2], 0.f, 1e-6f);
    EXPECT_NEAR(m.position_m[0], 40.f, 1e-3f);

    ASSERT_EQ(params.set("TRK_BED_SD", 0.f), core::ParamSetResult::Ok);
    ASSERT_EQ(params.set("TRK_LOST_TIME", 0.5f), core::ParamSetResult::Ok);
    for (int k = 0; k < 50; ++k) tick();  // lost: the next detection starts a new track
    detect(Eigen::Vector3f(40.f, 30.f, -3.f), 25.f);
    tick();
    EXPECT_NEAR(sub.peek().position_m[2], -3.f, 1e-3f);
}

// The turn rate is a random walk (its row of the transition is the identity), so over one 0.02 s
// tick without a detection its published variance grows by exactly sigma^2 dt of the noise in
// use: TRK_SIG_W_FAR's (0.02) while the last detection was far (5 m standard deviation each way,
// a mean variance of 25 m^2 over TRK_FAR_VAR), TRK_SIG_W's (0.05) once one is near (0.1 m).
float turn_variance_growth(TrackerTest& t, float detection_var, Eigen::Vector3f& p) {
    core::Subscription<msg::TargetPositionNedFiltered> sub(t.topics.target_position_ned_filtered);
    float growth = NAN;
    for (int k = 0; k < 50 * 10; ++k) {
        p.x() += 4.2f / TrackingModule::kRateHz;
        if (k % 25 == 0) t.detect(p, detection_var);
        const float before = sub.peek().var_turn_rate;
        t.tick();
        if (k % 25 == 16) growth = sub.peek().var_turn_rate - before;  // fused at 8 (0.15 s late)
    }
    return growth;
}

TEST_F(TrackerTest, TurnRateQuieterWhileTheDetectionsAreFar) {
    const float sig_w = params.get_float(params.find("TRK_SIG_W"));
    const float sig_w_far = params.get_float(params.find("TRK_SIG_W_FAR"));
    ASSERT_FLOAT_EQ(sig_w, 0.05f);
    ASSERT_FLOAT_EQ(sig_w_far, 0.02f);
    Eigen::Vector3f truck(0.f, -50.f, -1.f);  // driving north at 4.2 m/s
    const float far = turn_variance_growth(*this, 25.f, truck);
    EXPECT_TRUE(tracker.far());
    EXPECT_NEAR(far, sig_w_far * sig_w_far * 0.02f, 0.05f * sig_w_far * sig_w_far * 0.02f);
    const float near = turn_variance_growth(*this, 0.01f, truck);
    EXPECT_FALSE(tracker.far());
    EXPECT_NEAR(near, sig_w * sig_w * 0.02f, 0.05f * sig_w * sig_w * 0.02f);
}

// The truck seen in every 2 Hz frame (6 m/s, 0.3 m of noise): the published track is confirmed
// once its sixth detection (exposure 2.5 s after the first) has been fused, TRK_CAM_DELAY plus
// the detector's period (0.15 s) later, and not before. Coasting keeps it; a detection after the
// coast begins a run to earn it again. Detections that stop fitting (100 m off, gated) replace it
// after TRK_GATE_RESET (4) in a row, and the new track is not confirmed.
TEST_F(TrackerTest, ConfirmsTheTruckAndNotTheTrackThatReplacesIt) {
    core::Subscription<msg::TargetPositionNedFiltered> sub(topics.target_position_ned_filtered);
    std::mt19937 rng(5);
    std::normal_distribution<float> n(0.f, 0.3f);
    Eigen::Vector3f p(0.f, -50.f, -1.f);
    const Eigen::Vector3f v(0.f, 6.f, 0.f);
    const uint64_t first = clock.now;
    uint64_t confirmed_at = 0;
    for (int k = 0; k < 50 * 5; ++k) {
        if (k % 25 == 0) detect(p + Eigen::Vector3f(n(rng), n(rng), n(rng)), 0.09f);
        p += v / TrackingModule::kRateHz;
        tick();
        if (confirmed_at == 0 && sub.peek().confirmed) confirmed_at = clock.now;
    }
    ASSERT_NE(confirmed_at, 0u);
    const float after_s = static_cast<float>(confirmed_at - first) * 1e-6f;
    EXPECT_GE(after_s, 2.5f + 0.15f);
    EXPECT_LE(after_s, 2.5f + 0.15f + 0.02f + 1e-4f);
    EXPECT_EQ(sub.peek().gated, 0u);

    // Four seconds out of view: still confirmed while it coasts; the next detection (on the
    // truck, fused) begins a new run, confirmed again at its sixth.
    for (int k = 0; k < 50 * 4; ++k) {
        p += v / TrackingModule::kRateHz;
        tick();
        EXPECT_TRUE(sub.peek().confirmed) << k;
    }
    int fused = 0;
    for (int k = 0; k < 50 * 3 && fused < 6; ++k) {
        if (k % 25 == 0) detect(p + Eigen::Vector3f(n(rng), n(rng), n(rng)), 0.09f);
        p += v / TrackingModule::kRateHz;
        const uint32_t before = sub.peek().corrections;
        tick();
        if (sub.peek().corrections != before) ++fused;
        EXPECT_EQ(sub.peek().confirmed, fused == 0 || fused >= 6) << k;  // coasting until the first is fused
    }
    EXPECT_EQ(fused, 6);
    EXPECT_EQ(sub.peek().gated, 0u);

    for (int k = 0; k < 50 * 3; ++k) {
        if (k % 25 == 0) detect(p + Eigen::Vector3f(100.f, 0.f, 0.f), 0.09f);
        p += v / TrackingModule::kRateHz;
        tick();
        if (tracker.resets() == 0) {
            EXPECT_TRUE(sub.peek().confirmed) << k;
        }
    }
    EXPECT_EQ(tracker.resets(), 1u);
    EXPECT_FALSE(sub.peek().confirmed);
    EXPECT_TRUE(sub.peek().initialised);
}

// No truck, only stray detections, in 10 % of the 2 Hz frames (SIM_CAM_FALSE 0.1) for 20 minutes,
// anywhere in a 50 m x 40 m patch 50 m away with the camera's 10 % distance noise (5 m): tracks
// begin and are replaced, and none is ever confirmed (the expected number of confirmations over
// that time, from the rate TrackConfirmation's test checks, is 0.05).
TEST_F(TrackerTest, StrayDetectionsNeverConfirm) {
    core::Subscription<msg::TargetPositionNedFiltered> sub(topics.target_position_ned_filtered);
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    uint32_t detections = 0;
    bool ever = false;
    for (int k = 0; k < 50 * 60 * 20; ++k) {
        if (k % 25 == 0 && u(rng) < 0.1f) {
            detect(Eigen::Vector3f(50.f + 40.f * (u(rng) - 0.5f), 50.f * (u(rng) - 0.5f), -1.f), 25.f);
            ++detections;
        }
        tick();
        ever = ever || sub.peek().confirmed;
    }
    EXPECT_GT(detections, 200u);
    EXPECT_FALSE(ever);
}
