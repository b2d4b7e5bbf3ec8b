// The referee's judgement of the navigation estimate, against values worked out by hand.
#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "sim_host/sitl/estimation_math.hpp"
#include "sim_host/sitl/estimation_score.hpp"
#include "sim_host/sitl/referee.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Quaterniond rotation(double angle, const Eigen::Vector3d& axis) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

// exp(dtheta) as a quaternion, the way the definition composes it.
Eigen::Quaterniond exp_map(const Eigen::Vector3d& dtheta) {
    return dtheta.norm() == 0 ? Eigen::Quaterniond::Identity() : rotation(dtheta.norm(), dtheta);
}

sitl::TruthSample truth(uint64_t time_us, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity(),
                        const Eigen::Vector3d& p = Eigen::Vector3d::Zero(),
                        const Eigen::Vector3d& v = Eigen::Vector3d::Zero()) {
    sitl::TruthSample s;
    s.time_us = time_us;
    s.attitude = q;
    s.position_ned = p;
    s.velocity_ned = v;
    return s;
}

sitl::NavigationEstimate attitude_only(uint64_t time_us, const Eigen::Quaterniond& q) {
    sitl::NavigationEstimate e;
    e.attitude_valid = true;
    e.attitude_time_us = time_us;
    e.attitude = q;
    return e;
}

}  // namespace

TEST(AttitudeError, IsTheNedRotationVectorFromEstimateToTruth) {
    // Estimated yaw 0.7 rad; the truth is it tilted 0.1 rad about North (in NED, not the body).
    const Eigen::Quaterniond est = rotation(0.7, Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d d = sitl::attitude_error_ned(rotation(0.1, Eigen::Vector3d::UnitX()) * est, est);
    EXPECT_NEAR(d.x(), 0.1, 1e-12);
    EXPECT_NEAR(d.y(), 0.0, 1e-12);
    EXPECT_NEAR(d.z(), 0.0, 1e-12);
    EXPECT_NEAR(sitl::tilt_error(d), 0.1, 1e-12);
}

TEST(AttitudeError, YawErrorIsWrappedAcrossPi) {
    // True yaw pi - 0.02, estimated -pi + 0.03: 2 pi - 0.05 apart one way, -0.05 the short way.
    const Eigen::Vector3d d = sitl::attitude_error_ned(rotation(kPi - 0.02, Eigen::Vector3d::UnitZ()),
                                                       rotation(-kPi + 0.03, Eigen::Vector3d::UnitZ()));
    EXPECT_NEAR(d.z(), -0.05, 1e-12);
    EXPECT_NEAR(sitl::tilt_error(d), 0.0, 1e-12);
}

TEST(AttitudeError, SignOfTheQuaternionDoesNotMatter) {
    Eigen::Quaterniond est = rotation(0.3, Eigen::Vector3d(1, 2, 3));
    Eigen::Quaterniond truth_q = exp_map({0.02, -0.01, 0.05}) * est;
    est.coeffs() = -est.coeffs();
    const Eigen::Vector3d d = sitl::attitude_error_ned(truth_q, est);
    EXPECT_NEAR(d.x(), 0.02, 1e-12);
    EXPECT_NEAR(d.y(), -0.01, 1e-12);
    EXPECT_NEAR(d.z(), 0.05, 1e-12);
}

TEST(Nees, DiagonalAndCoupledCovariances) {
    double v = 0;
    // e = (1, 2, 0), P = diag(1, 4, 9): 1/1 + 4/4 + 0 = 2.
    const float diag[6] = {1, 0, 0, 4, 0, 9};
    ASSERT_TRUE(sitl::nees3({1, 2, 0}, sitl::symmetric_from_upper(diag), v));
    EXPECT_NEAR(v, 2.0, 1e-12);
    // P = [[2 1 0] [1 2 0] [0 0 1]], e = (1, 1, 1): the xy block's inverse is [[2 -1] [-1 2]] / 3,
    // so (2 - 1 - 1 + 2) / 3 + 1 = 5/3.
    const float coupled[6] = {2, 1, 0, 2, 0, 1};
    ASSERT_TRUE(sitl::nees3({1, 1, 1}, sitl::symmetric_from_upper(coupled), v));
    EXPECT_NEAR(v, 5.0 / 3.0, 1e-12);
}

TEST(Nees, EqualsTheQuadraticFormWithTheInverse) {
    // Random covariances A A^T + 0.01 I, from tiny to large and strongly coupled, against
    // e^T P^-1 e with Eigen's inverse.
    uint32_t x = 99;
    auto uniform = [&x] { return ((x = x * 1664525u + 1013904223u) >> 8) / 16777216.0 * 2.0 - 1.0; };
    for (int k = 0; k < 500; ++k) {
        Eigen::Matrix3d a;
        for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = uniform() * std::pow(10.0, k % 5 - 2);
        const Eigen::Matrix3d P = a * a.transpose() + 0.01 * Eigen::Matrix3d::Identity();
        const Eigen::Vector3d e(uniform(), uniform(), uniform());
        double v = 0;
        ASSERT_TRUE(sitl::nees3(e, P, v)) << k;
        const double want = e.dot(P.inverse() * e);
        EXPECT_NEAR(v, want, 1e-9 * (1 + want)) << k;
    }
}

TEST(Nees, RefusesACovarianceThatIsNotPositiveDefinite) {
    double v = -1;
    const float zero[6] = {};
    EXPECT_FALSE(sitl::nees3({1, 0, 0}, sitl::symmetric_from_upper(zero), v));
    const float indefinite[6] = {1, 2, 0, 1, 0, 1};  // eigenvalues -1, 1, 3
    EXPECT_FALSE(sitl::nees3({1, 0, 0}, sitl::symmetric_from_upper(indefinite), v));
    EXPECT_EQ(v, -1);
}

TEST(TruthHistory, InterpolatesAndForgetsWhatIsOlderThanItsSpan) {
    sitl::TruthHistory h(1000000);
    for (uint64_t k = 0; k <= 200; ++k) h.push(truth(k * 10000, rotation(0.001 * static_cast<double>(k), Eigen::Vector3d::UnitZ()),
                                                     {static_cast<double>(k) * 0.01, 0, 0}));
    sitl::TruthSample s;
    ASSERT_TRUE(h.at(1505000, s));  // halfway between 1.50 s and 1.51 s
    EXPECT_NEAR(s.position_ned.x(), 1.505, 1e-12);
    EXPECT_NEAR(sitl::attitude_error_ned(s.attitude, Eigen::Quaterniond::Identity()).z(), 0.1505, 1e-12);
    EXPECT_TRUE(h.at(1000000, s));   // exactly the span behind the newest: kept
    EXPECT_FALSE(h.at(990000, s));   // older: gone
    EXPECT_FALSE(h.at(2000001, s));  // not yet
}

TEST(EstimationScore, ConstantRollErrorGivesTiltRmsAndMax) {
    sitl::EstimationScore score;
    const Eigen::Quaterniond est = rotation(-1.2, Eigen::Vector3d::UnitZ());
    const Eigen::Quaterniond q_true = rotation(0.1, Eigen::Vector3d::UnitX()) * est;
    for (uint64_t k = 1; k <= 100; ++k) score.observe(truth(k * 4000, q_true), attitude_only(k * 4000, est), nullptr);
    sitl::RunResult r;
    score.fill(r);
    EXPECT_NEAR(r.est_tilt_rms_rad, 0.1, 1e-9);
    EXPECT_NEAR(r.est_tilt_max_rad, 0.1, 1e-9);
    EXPECT_NEAR(r.est_yaw_rms_rad, 0.0, 1e-9);
    // No position estimate, no estimator_status: those figures are absent, not zero.
    EXPECT_TRUE(std::isnan(r.est_pos_rms_m));
    EXPECT_TRUE(std::isnan(r.nees_attitude_mean));
    EXPECT_EQ(r.nees_attitude_samples, 0u);
}

TEST(EstimationScore, YawErrorsGiveRmsAndWorstMagnitude) {
    // Half the ticks 0.05 rad of yaw error, half -0.15: RMS sqrt((0.0025 + 0.0225) / 2) = 0.111803,
    // worst 0.15.
    sitl::EstimationScore score;
    for (uint64_t k = 1; k <= 100; ++k) {
        const double yaw_error = k % 2 ? 0.05 : -0.15;
        const Eigen::Quaterniond est = rotation(0.4, Eigen::Vector3d::UnitY());
        score.observe(truth(k * 4000, rotation(yaw_error, Eigen::Vector3d::UnitZ()) * est), attitude_only(k * 4000, est),
                      nullptr);
        EXPECT_NEAR(score.last().yaw_rad, yaw_error, 1e-12);
        EXPECT_NEAR(score.last().tilt_rad, 0.0, 1e-12);
    }
    sitl::RunResult r;
    score.fill(r);
    EXPECT_NEAR(r.est_yaw_rms_rad, std::sqrt(0.0125), 1e-9);
    EXPECT_NEAR(r.est_yaw_max_rad, 0.15, 1e-9);
}

TEST(EstimationScore, PositionAndVelocityErrors) {
    sitl::EstimationScore score;
    sitl::NavigationEstimate e;
    e.position_valid = true;
    e.position_ned = {1, 2, 3};
    e.velocity_ned = {0, 0, 0};
    // Errors (3, 4, 0) -> 5 m and (0, 0.6, 0.8) -> 1 m/s every tick.
    for (uint64_t k = 1; k <= 10; ++k) {
        e.position_time_us = k * 4000;
        score.observe(truth(k * 4000, Eigen::Quaterniond::Identity(), {4, 6, 3}, {0, 0.6, 0.8}), e, nullptr);
    }
    sitl::RunResult r;
    score.fill(r);
    EXPECT_NEAR(r.est_pos_rms_m, 5.0, 1e-12);
    EXPECT_NEAR(r.est_pos_max_m, 5.0, 1e-12);
    EXPECT_NEAR(r.est_vel_rms_m_s, 1.0, 1e-12);
    EXPECT_TRUE(std::isnan(r.est_tilt_rms_rad));
}

TEST(EstimationScore, NeesComparesTheHorizonStateWithTheTruthOfItsInstant) {
    // The truth moves north at 1 m/s; the horizon lags 0.2 s. Its position (0, 0, 0) at 1.0 s is
    // 1 m behind the truth of that instant (1.2 m behind the present): with P = I, NEES 1, not 1.44.
    // Its attitude is off by (0.1, 0, 0.2) rad against P = diag(0.01, 0.01, 0.04): 1 + 0 + 1 = 2.
    // Its velocity by (0.5, 0, 0) against 0.25 I: 1.
    sitl::EstimationScore score;
    const Eigen::Quaterniond q_true = rotation(0.5, Eigen::Vector3d::UnitZ());
    for (uint64_t k = 0; k < 120; ++k) {
        score.observe(truth(k * 10000, q_true, {0.01 * static_cast<double>(k), 0, 0}, {1, 0, 0}), {}, nullptr);
    }
    sitl::HorizonEstimate h;
    h.time_us = 1000000;
    h.attitude = exp_map({-0.1, 0, -0.2}) * q_true;  // so that q_true = exp((0.1, 0, 0.2)) * h.attitude
    h.velocity_ned = {0.5, 0, 0};
    h.position_ned = {0, 0, 0};
    h.cov_attitude = Eigen::Vector3d(0.01, 0.01, 0.04).asDiagonal();
    h.cov_velocity = 0.25 * Eigen::Matrix3d::Identity();
    h.cov_position = Eigen::Matrix3d::Identity();
    score.observe(truth(1200000, q_true, {1.2, 0, 0}, {1, 0, 0}), {}, &h);
    EXPECT_NEAR(score.last().nees_position, 1.0, 1e-9);
    EXPECT_NEAR(score.last().nees_attitude, 2.0, 1e-9);
    EXPECT_NEAR(score.last().nees_velocity, 1.0, 1e-9);
    // A second status at 1.005 s, between two truth samples: the truth there is 1.005 m north.
    h.time_us = 1005000;
    score.observe(truth(1210000, q_true, {1.21, 0, 0}, {1, 0, 0}), {}, &h);
    EXPECT_NEAR(score.last().nees_position, 1.005 * 1.005, 1e-9);
    // One older than the kept second of truth: nothing to compare with, skipped.
    h.time_us = 100000;
    score.observe(truth(1220000, q_true, {1.22, 0, 0}, {1, 0, 0}), {}, &h);
    EXPECT_TRUE(std::isnan(score.last().nees_position));
    sitl::RunResult r;
    score.fill(r);
    EXPECT_EQ(r.nees_position_samples, 2u);
    EXPECT_NEAR(r.nees_position_mean, (1.0 + 1.005 * 1.005) / 2, 1e-9);
    EXPECT_NEAR(r.nees_attitude_mean, 2.0, 1e-9);
    EXPECT_NEAR(r.nees_velocity_mean, 1.0, 1e-9);
}

TEST(Referee, ScoresTheEstimateItIsGivenAndReportsAbsentOnesAsNull) {
    sitl::Referee ref(sitl::MissionKind::Hover, sitl::RefereeConfig{});
    for (int k = 1; k <= 50; ++k) {
        sitl::RefereeInput in;
        in.t_s = 0.004 * k;
        in.attitude_ned = rotation(0.1, Eigen::Vector3d::UnitY());  // pitched 0.1 rad, estimate level
        in.estimate.attitude_valid = true;
        in.estimate.attitude_time_us = static_cast<uint64_t>(4000 * k);
        ref.observe(in);
    }
    sitl::RunResult r;
    ref.fill(r, false);
    EXPECT_NEAR(r.est_tilt_rms_rad, 0.1, 1e-6);
    const std::string json = sitl::format_json(r);
    EXPECT_NE(json.find("\"est_tilt_rms_rad\":0.10000"), std::string::npos) << json;
    EXPECT_NE(json.find("\"est_pos_rms_m\":null"), std::string::npos) << json;
    EXPECT_NE(json.find("\"nees_attitude_mean\":null,\"nees_attitude_samples\":0"), std::string::npos) << json;
    const std::string text = sitl::format_summary(r);
    EXPECT_NE(text.find("tilt RMS 0.1000 rad (max 0.1000)"), std::string::npos) << text;
    EXPECT_NE(text.find("mean NEES (3 dof): attitude n/a"), std::string::npos) << text;
}
