#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Cholesky>

#include "firmware/modules/tracking/tracking_module.hpp"
#include "module_fixture.hpp"

using tracking::TrackingModule;

namespace {

// The chi-square quantile by Wilson and Hilferty's cube-root approximation (exact to well under
// a percent at the hundreds of degrees of freedom used here): k (1 - 2/(9k) + z sqrt(2/(9k)))^3.
double chi2_quantile(double z, double k) {
    const double c = 2.0 / (9.0 * k);
    return k * std::pow(1.0 - c + z * std::sqrt(c), 3.0);
}

// A truck driven by the turn model's own stochastic law (the truth integrated by Euler at 1 kHz,
// not by the filter's closed form): turn rate a random walk, white acceleration per axis.
struct StochasticTruck {
    Eigen::Vector3d p{0.0, -50.0, -1.0};
    Eigen::Vector3d v{4.2, 0.0, 0.0};
    double w = 4.2 / 50.0;  // a 50 m bend, as the road's loops
    double sigma_v = 0.2, sigma_vz = 0.1, sigma_w = 0.05;
    void step(double dt, std::mt19937& rng) {
        std::normal_distribution<double> n(0.0, 1.0);
        const double s = std::sqrt(dt);
        w += sigma_w * s * n(rng);
        const Eigen::Vector3d a(-w * v.y(), w * v.x(), 0.0);
        p += v * dt;
        v += a * dt + Eigen::Vector3d(sigma_v * s * n(rng), sigma_v * s * n(rng), sigma_vz * s * n(rng));
    }
};

struct TimingTest : ::testing::Test, test_support::ModuleFixture {
    TrackingModule tracker{context()};
    core::Subscription<msg::TargetPositionNedFiltered> out{topics.target_position_ned_filtered};
    void SetUp() override { ASSERT_TRUE(tracker.init()); }
    void publish_detection(uint64_t stamp_us, const Eigen::Vector3f& p, const Eigen::Matrix3f& r) {
        msg::TargetPositionNed m;
        m.timestamp_us = stamp_us;
        for (int i = 0; i < 3; ++i) {
            m.position_m[i] = p(i);
            for (int j = 0; j < 3; ++j) m.covariance_m2[3 * i + j] = r(i, j);
        }
        topics.target_position_ned.publish(m);
    }
};

// Detections of a turning truck at 2 Hz, each delivered 0.1 s after its exposure: over 300 of
// them (after the first 20 s) the mean NIS of the turn model lies inside the 95 % band of a
// chi-square of 3 x 300 degrees of freedom over 300 ([2.67, 3.34]): the filter's innovations
// are as large as it says they are. The constant-velocity model on the same bend is not
// consistent: its innovations carry the lag of every turn.
double mean_nis_on_a_bend(TimingTest& t, int model, int& samples) {
    EXPECT_EQ(t.params.set("TRK_MODEL", static_cast<int32_t>(model)), core::ParamSetResult::Ok);
    EXPECT_EQ(t.params.set("TRK_CAM_DELAY", 0.1f), core::ParamSetResult::Ok);
    StochasticTruck truck;
    // The filter told the truth's own noise (whatever the defaults are).
    EXPECT_EQ(t.params.set("TRK_SIG_VX", static_cast<float>(truck.sigma_v)), core::ParamSetResult::Ok);
    EXPECT_EQ(t.params.set("TRK_SIG_VY", static_cast<float>(truck.sigma_v)), core::ParamSetResult::Ok);
    EXPECT_EQ(t.params.set("TRK_SIG_VZ", static_cast<float>(truck.sigma_vz)), core::ParamSetResult::Ok);
    EXPECT_EQ(t.params.set("TRK_SIG_W", static_cast<float>(truck.sigma_w)), core::ParamSetResult::Ok);
    // This truck's height wanders (sigma_vz): no flat road, so no prior on the bed's height
    // (with it the constant-velocity model's resets start at -1 m, tens of metres off by then).
    EXPECT_EQ(t.params.set("TRK_BED_SD", 0.f), core::ParamSetResult::Ok);
    std::mt19937 rng(11);
    std::normal_distribution<float> n(0.f, 1.f);
    Eigen::Matrix3f r;
    r << 1.0f, 0.3f, 0.f, 0.3f, 0.8f, 0.1f, 0.f, 0.1f, 0.25f;
    const Eigen::Matrix3f l = r.llt().matrixL();
    struct Pending {
        uint64_t exposure_us;
        Eigen::Vector3f z;
    } pending{0, Eigen::Vector3f::Zero()};
    bool waiting = false;
    double sum = 0.0;
    samples = 0;
    uint32_t seen = 0;
    const uint64_t start = t.clock.now;
    for (int k = 1; k <= 180000; ++k) {  // 180 s at 1 kHz
        truck.step(1e-3, rng);
        const uint64_t now = start + static_cast<uint64_t>(k) * 1000u;
        if (k % 500 == 0) {  // an exposure
            const Eigen::Vector3f noise = l * Eigen::Vector3f(n(rng), n(rng), n(rng));
            pending = {now, truck.p.cast<float>() + noise};
            waiting = true;
        }
        if (waiting && now >= pending.exposure_us + 100000u) {
            t.publish_detection(pending.exposure_us, pending.z, r);
            waiting = false;
        }
        if (k % 20 == 0) {  // the tracker's 50 Hz
            t.clock.now = now;
            t.tracker.update();
            msg::TargetPositionNedFiltered m;
            t.out.copy(m);
            const uint32_t fused = m.corrections + m.gated;
            if (fused != seen) {
                seen = fused;
                if (k > 20000) {
                    sum += m.nis;
                    ++samples;
                }
            }
        }
    }
    std::printf("model %d: mean NIS %.3f over %d\n", model, sum / samples, samples);
    return samples > 0 ? sum / samples : 0.0;
}

TEST_F(TimingTest, TurnModelNisInsideItsBandOnABend) {
    int samples = 0;
    const double nis = mean_nis_on_a_bend(*this, 1, samples);
    ASSERT_GE(samples, 300);
    const double k = 3.0 * samples;
    EXPECT_GT(nis, chi2_quantile(-1.96, k) / samples);
    EXPECT_LT(nis, chi2_quantile(1.96, k) / samples);
    EXPECT_EQ(tracker.model(), TrackingModule::Model::ConstantTurn);
    EXPECT_EQ(tracker.resets(), 0u);
}

TEST_F(TimingTest, ConstantVelocityModelIsInconsistentOnTheSameBend) {
    int samples = 0;
    const double nis = mean_nis_on_a_bend(*this, 0, samples);
    ASSERT_GE(samples, 300);
    EXPECT_GT(nis, chi2_quantile(1.96, 3.0 * samples) / samples);
}

// A truck on a straight road at 6 m/s seen at 2 Hz, each detection delivered 0.3 s after its
// exposure. Stamped with the exposure and TRK_CAM_DELAY = 0.3 s, the track sits on the truck;
// stamped with the arrival (the delay ignored), it trails by v * 0.3 = 1.8 m. So the first
// figure is the delay's handling, not luck.
double along_track_error(TimingTest& t, bool stamp_with_exposure) {
    EXPECT_EQ(t.params.set("TRK_CAM_DELAY", 0.3f), core::ParamSetResult::Ok);
    std::mt19937 rng(5);
    std::normal_distribution<float> n(0.f, 0.3f);
    const Eigen::Vector3f v(0.f, 6.f, 0.f);
    const Eigen::Matrix3f r = Eigen::Matrix3f::Identity() * 0.09f;
    const uint64_t start = t.clock.now;
    auto truth = [&](uint64_t us) -> Eigen::Vector3f {
        return Eigen::Vector3f(10.f, -50.f, -1.f) + v * (static_cast<float>(us - start) * 1e-6f);
    };
    double sum = 0.0;
    int count = 0;
    for (int k = 1; k <= 50 * 60; ++k) {  // 60 s of 50 Hz ticks
        t.clock.now = start + static_cast<uint64_t>(k) * 20000u;
        if (k % 25 == 0 && k > 15) {  // delivered now, exposed 0.3 s (15 ticks) ago
            const uint64_t exposure = t.clock.now - 300000u;
            const Eigen::Vector3f z = truth(exposure) + Eigen::Vector3f(n(rng), n(rng), n(rng));
            t.publish_detection(stamp_with_exposure ? exposure : t.clock.now, z, r);
        }
        t.tracker.update();
        if (k > 50 * 30) {
            const msg::TargetPositionNedFiltered& m = t.out.peek();
            sum += truth(t.clock.now).y() - m.position_m[1];
            ++count;
        }
    }
    return sum / count;
}

TEST_F(TimingTest, ExposureTimeFusionKeepsUpWithADelayedCamera) {
    const double lag = along_track_error(*this, true);
    EXPECT_LT(std::fabs(lag), 0.15);
}

TEST_F(TimingTest, ArrivalTimeFusionTrailsByTheDelay) {
    const double lag = along_track_error(*this, false);
    EXPECT_NEAR(lag, 6.0 * 0.3, 0.3);
}

// A detection 20 m off a settled track fails the innovation gate: counted, the track unmoved.
// TRK_GATE_RESET of them in a row say the track is the wrong one: a new one starts there.
TEST_F(TimingTest, GateRejectsAJumpAndANewTrackFollowsAPersistentOne) {
    ASSERT_EQ(params.set("TRK_CAM_DELAY", 0.f), core::ParamSetResult::Ok);
    const Eigen::Matrix3f r = Eigen::Matrix3f::Identity();
    const Eigen::Vector3f parked(5.f, 5.f, -1.f);
    for (int k = 1; k <= 50 * 20; ++k) {
        clock.now += 20000u;
        if (k % 25 == 0 && k < 50 * 20) publish_detection(clock.now, parked, r);
        tracker.update();
    }
    // (the last one had to wait out the detector's latency, 0.05 s, before it was fused)
    const msg::TargetPositionNedFiltered before = out.peek();
    ASSERT_EQ(before.gated, 0u);
    const int reset_after = params.get_int(params.find("TRK_GATE_RESET"));
    ASSERT_EQ(reset_after, 4);
    for (int j = 1; j <= reset_after; ++j) {
        for (int k = 0; k < 25; ++k) {
            clock.now += 20000u;
            if (k == 0) publish_detection(clock.now, parked + Eigen::Vector3f(20.f, 0.f, 0.f), r);
            tracker.update();
        }
        const msg::TargetPositionNedFiltered& m = out.peek();
        if (j < reset_after) {
            EXPECT_EQ(m.gated, static_cast<uint32_t>(j));
            EXPECT_GT(m.nis, 16.3f);
            EXPECT_NEAR(m.position_m[0], parked.x(), 0.5f);
            EXPECT_EQ(m.corrections, before.corrections);
            EXPECT_EQ(tracker.resets(), 0u);
        } else {
            EXPECT_EQ(tracker.resets(), 1u);
            EXPECT_NEAR(m.position_m[0], parked.x() + 20.f, 0.5f);
        }
    }
}

// An S-bend: the truck turns one way at 0.3 rad/s (a 20 m bend at 6 m/s) for 20 s, then the
// other way at once, precise detections at 2 Hz. The track, sure of its turn rate, swings its
// velocity the wrong way; the second detection after the reversal fails the plain filter's gate
// (TRK_MAN_ACC 0: it coasts on the old bend), while as a manoeuvre (its NIS above TRK_MAN_NIS)
// it is fused: 1.5 s after the reversal the turn rate has changed sign and the velocity is
// within 0.3 m/s, where the plain filter is still more than 0.6 m/s off.
struct Reversal {
    float velocity_error = 0.f;
    float turn_rate = 0.f;
};
Reversal after_a_reversal(TimingTest& t, float manoeuvre_acc) {
    EXPECT_EQ(t.params.set("TRK_CAM_DELAY", 0.f), core::ParamSetResult::Ok);
    EXPECT_EQ(t.params.set("TRK_MAN_ACC", manoeuvre_acc), core::ParamSetResult::Ok);
    const Eigen::Matrix3f r = Eigen::Matrix3f::Identity() * 0.0025f;
    Eigen::Vector2f p(0.f, 0.f), v(6.f, 0.f);
    float w = -0.3f;
    const float dt = 0.02f;
    for (int k = 1; k <= 50 * 21.5f; ++k) {
        if (k == 50 * 20) w = 0.3f;
        const float c = std::cos(w * dt), s = std::sin(w * dt);
        v = Eigen::Vector2f(c * v.x() - s * v.y(), s * v.x() + c * v.y());
        p += v * dt;
        t.clock.now += 20000u;
        if (k % 25 == 0) t.publish_detection(t.clock.now, Eigen::Vector3f(p.x(), p.y(), -1.f), r);
        t.tracker.update();
    }
    const msg::TargetPositionNedFiltered& m = t.out.peek();
    Reversal out;
    out.velocity_error = std::hypot(m.velocity_m_s[0] - v.x(), m.velocity_m_s[1] - v.y());
    out.turn_rate = m.turn_rate_rad_s;
    return out;
}

TEST_F(TimingTest, AManoeuvreIsFusedNotCoastedThrough) {
    const Reversal with = after_a_reversal(*this, 1.f);
    EXPECT_GT(tracker.manoeuvres(), 0u);
    EXPECT_GT(with.turn_rate, 0.f);
    EXPECT_LT(with.velocity_error, 0.3f);
}

TEST_F(TimingTest, WithoutTheManoeuvreTheTrackLagsTheReversal) {
    const Reversal without = after_a_reversal(*this, 0.f);
    EXPECT_EQ(tracker.manoeuvres(), 0u);
    EXPECT_GT(without.velocity_error, 0.6f);
}

}  // namespace
