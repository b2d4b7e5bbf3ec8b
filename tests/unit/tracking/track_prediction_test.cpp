#include <gtest/gtest.h>

#include "firmware/modules/tracking/constant_velocity_model.hpp"
#include "firmware/modules/tracking/track_prediction.hpp"

using tracking::TrackState;

namespace {
TrackState moving_track() {
    TrackState s;
    s.position = Eigen::Vector3f(3.f, -50.f, -1.2f);
    s.velocity = Eigen::Vector3f(-1.5f, 4.2f, 0.f);
    s.var_position = Eigen::Vector3f(0.2f, 0.3f, 0.5f);
    s.var_velocity = Eigen::Vector3f(0.05f, 0.08f, 0.02f);
    s.cov_position_velocity = Eigen::Vector3f(0.01f, -0.02f, 0.f);
    s.sigma_position = Eigen::Vector3f(0.f, 0.1f, 0.f);
    s.sigma_velocity = Eigen::Vector3f(0.2f, 0.2f, 0.1f);
    return s;
}
}  // namespace

// The mean follows the closed-form constant-velocity motion p + v t, whatever the speed, and
// the velocity is unchanged; the input is not modified.
TEST(TrackPrediction, MeanIsConstantVelocityMotion) {
    const TrackState s = moving_track();
    for (float t : {0.f, 0.02f, 0.5f, 2.f, 7.5f}) {
        const TrackState p = tracking::predict_track(s, t);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(p.position(i), s.position(i) + s.velocity(i) * t, 1e-4f);
            EXPECT_FLOAT_EQ(p.velocity(i), s.velocity(i));
        }
    }
    EXPECT_FLOAT_EQ(moving_track().position.y(), s.position.y());
}

// The covariance is the closed-form one, and the same as the filter's own Van Loan transition
// and noise stepped over the same time: the follower's prediction is the tracker's.
TEST(TrackPrediction, CovarianceMatchesVanLoanSteps) {
    const TrackState s = moving_track();
    tracking::TargetFilter f;
    tracking::TargetFilter::StateVector w;
    w << s.sigma_position, s.sigma_velocity;
    const float dt = 0.02f;
    f.init(tracking::constant_velocity_f(), tracking::position_measurement_h(), dt,
           tracking::TargetFilter::StateVector::Zero(), tracking::TargetFilter::StateVector::Ones(), w);
    tracking::TargetFilter::StateMatrix p = tracking::TargetFilter::StateMatrix::Zero();
    tracking::TargetFilter::StateVector x;
    x << s.position, s.velocity;
    for (int i = 0; i < 3; ++i) {
        p(i, i) = s.var_position(i);
        p(i + 3, i + 3) = s.var_velocity(i);
        p(i, i + 3) = p(i + 3, i) = s.cov_position_velocity(i);
    }
    f.set_state(x);
    f.set_covariance(p);
    const int steps = 100;  // 2 s
    for (int k = 0; k < steps; ++k) f.predict();
    const TrackState q = tracking::predict_track(s, steps * dt);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(q.position(i), f.state()(i), 1e-3f);
        EXPECT_NEAR(q.var_position(i), f.covariance()(i, i), 2e-4f * (1.f + q.var_position(i)));
        EXPECT_NEAR(q.var_velocity(i), f.covariance()(i + 3, i + 3), 1e-4f);
        EXPECT_NEAR(q.cov_position_velocity(i), f.covariance()(i, i + 3), 1e-4f);
    }
    // Hand check on north: P_pp + 2 t P_pv + t^2 P_vv + sv^2 t^3 / 3.
    const float t = 2.f;
    EXPECT_NEAR(q.var_position.x(), 0.2f + 2.f * t * 0.01f + t * t * 0.05f + 0.04f * t * t * t / 3.f, 1e-5f);
}

// Uncertainty grows with the horizon, whichever way: a prediction is never surer than the track.
TEST(TrackPrediction, VarianceGrowsWithHorizon) {
    const TrackState s = moving_track();
    float last = 0.f;
    for (float t : {0.f, 0.5f, 1.f, 2.f, 4.f}) {
        const float v = tracking::predict_track(s, t).var_position.y();
        EXPECT_GE(v, last);
        last = v;
    }
    EXPECT_GT(tracking::predict_track(s, -1.f).var_velocity.x(), s.var_velocity.x());
}
