// IMU samples lost on the way (a CAN transfer dropped): the estimator counts them from the
// sensor's own period and, near a surface, widens the velocity's uncertainty by EST_GAP_NOISE
// per lost sample, because the one lost may be a touchdown's impulse: seen in the SITL with 1 % CAN frame loss,
// the sample that carried a 0.56 m/s stop on the platform went missing and the filter, sure of
// its velocity, refused every fix after it.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/modules/estimator/nav_estimator.hpp"

namespace {

constexpr float kG = 9.80665f;
constexpr float kDt = 0.004f;

struct GapRun {
    float velocity_error_after_1s = 0.f;  // |estimate - truth| 1 s after the lost impulse
    uint32_t velocity_rejections = 0;     // of the fix's velocity, after it
    uint32_t lost = 0;
};

// Sinks at 0.56 m/s, level, for 5 s; at 5 s the vehicle stops in one IMU interval (what the
// physics' contact does) and exactly that sample is lost; fixes (10 Hz, exact) say so after.
GapRun sink_then_stop(float gap_noise, bool near_surface) {
    estimator::NavEstimatorConfig c;
    c.fix_delay_s = 0.f;
    c.use_mag = false;
    c.filter.gap_velocity_sd = gap_noise;
    estimator::NavEstimator nav;
    nav.configure(c);
    nav.set_near_surface(near_surface);
    const float v0 = 0.56f;
    const Eigen::Vector3f rest_force(0.f, 0.f, -kG);  // level: the accelerometer reads -g
    GapRun r;
    uint32_t rejected_before = 0;
    const int stop = 1250;  // sample index of the stop: t = 5 s
    for (int k = 1; k <= 1500; ++k) {
        const uint64_t t_us = static_cast<uint64_t>(k) * 4000u;
        const float t = static_cast<float>(k) * kDt;
        const bool moving = k < stop;
        if (k % 25 == 0) {
            estimator::FixMeasurement f;
            f.time_us = t_us;
            f.position = Eigen::Vector3f(0.f, 0.f, moving ? -10.f + v0 * t : -10.f + v0 * stop * kDt);
            f.velocity = Eigen::Vector3f(0.f, 0.f, moving ? v0 : 0.f);
            f.position_sd = 0.05f;
            f.velocity_sd = 0.05f;
            f.has_velocity = true;
            nav.add_fix(f);
        }
        if (k == stop) {
            rejected_before = nav.velocity_group().rejected;
            continue;  // the impulse's sample never arrives
        }
        const float dt = k == stop + 1 ? 2.f * kDt : kDt;
        nav.add_imu(t_us, Eigen::Vector3f::Zero(), rest_force, dt);
        if (k == stop + 250) r.velocity_error_after_1s = nav.output().velocity.norm();
    }
    r.velocity_rejections = nav.velocity_group().rejected - rejected_before;
    r.lost = nav.lost_imu_samples();
    return r;
}

}  // namespace

TEST(ImuGap, LostSamplesAreCountedFromTheSensorsPeriod) {
    estimator::NavEstimator nav;
    estimator::NavEstimatorConfig c;
    c.use_mag = false;
    nav.configure(c);
    uint64_t t = 0;
    const Eigen::Vector3f force(0.f, 0.f, -kG);
    for (int k = 0; k < 100; ++k) nav.add_imu(t += 4000, Eigen::Vector3f::Zero(), force, kDt);
    EXPECT_EQ(nav.lost_imu_samples(), 0u);
    EXPECT_NEAR(nav.imu_period_s(), kDt, 1e-6f);
    nav.add_imu(t += 8000, Eigen::Vector3f::Zero(), force, 2.f * kDt);  // one lost
    EXPECT_EQ(nav.lost_imu_samples(), 1u);
    nav.add_imu(t += 16000, Eigen::Vector3f::Zero(), force, 4.f * kDt);  // three more
    EXPECT_EQ(nav.lost_imu_samples(), 4u);
    // Jitter within half a period is no loss, and the gaps did not move the period.
    nav.add_imu(t += 5000, Eigen::Vector3f::Zero(), force, 1.25f * kDt);
    EXPECT_EQ(nav.lost_imu_samples(), 4u);
    EXPECT_NEAR(nav.imu_period_s(), kDt, 0.05f * kDt);
}

TEST(ImuGap, ALostImpulseIsCorrectedByTheNextFixes) {
    const GapRun widened = sink_then_stop(0.3f, true);
    EXPECT_EQ(widened.lost, 1u);
    EXPECT_EQ(widened.velocity_rejections, 0u);
    EXPECT_LT(widened.velocity_error_after_1s, 0.05f);
    // The second method, the same scene without the widening (none asked, or the loss taken as
    // one in free flight): the filter is sure of its 0.56 m/s (5 sigma of it is far less) and
    // refuses the fixes that tell the truth.
    for (const GapRun& sure : {sink_then_stop(0.f, true), sink_then_stop(0.3f, false)}) {
        EXPECT_EQ(sure.lost, 1u);
        EXPECT_GT(sure.velocity_rejections, 5u);
        EXPECT_GT(sure.velocity_error_after_1s, 0.3f);
    }
}
