#include <gtest/gtest.h>

#include <random>

#include "firmware/modules/tracking/constant_velocity_model.hpp"
#include "firmware/modules/tracking/noise_change.hpp"

using tracking::KalmanFilter;
using tracking::TargetFilter;

namespace {
// Fixed-size only: the firmware's EIGEN_NO_MALLOC reaches the tests too.
template <class A, class B>
void expect_near_matrix(const A& a, const B& b, float tol) {
    ASSERT_EQ(a.rows(), b.rows());
    ASSERT_EQ(a.cols(), b.cols());
    for (int i = 0; i < a.rows(); ++i)
        for (int j = 0; j < a.cols(); ++j) EXPECT_NEAR(a(i, j), b(i, j), tol) << "at (" << i << "," << j << ")";
}
}  // namespace

// Van Loan's Phi and Q against the closed form of the constant-velocity model with white noise on
// every state: Phi = [I dt*I; 0 I], Q_pp = sp^2 dt + sv^2 dt^3/3, Q_pv = sv^2 dt^2/2, Q_vv = sv^2 dt.
TEST(KalmanFilter, VanLoanMatchesConstantVelocityClosedForm) {
    const float dt = 0.1f;
    TargetFilter::StateVector w;
    w << 0.3f, 0.2f, 0.1f, 0.5f, 0.7f, 0.9f;
    TargetFilter kf;
    kf.init(tracking::constant_velocity_f(), tracking::position_measurement_h(), dt, TargetFilter::StateVector::Zero(),
            TargetFilter::StateVector::Ones(), w);

    Eigen::Matrix<float, 6, 6> phi = Eigen::Matrix<float, 6, 6>::Identity();
    phi.topRightCorner<3, 3>() = dt * Eigen::Matrix3f::Identity();
    Eigen::Matrix<float, 6, 6> q = Eigen::Matrix<float, 6, 6>::Zero();
    for (int i = 0; i < 3; ++i) {
        const float sp2 = w(i) * w(i), sv2 = w(i + 3) * w(i + 3);
        q(i, i) = sp2 * dt + sv2 * dt * dt * dt / 3.f;
        q(i, i + 3) = q(i + 3, i) = sv2 * dt * dt / 2.f;
        q(i + 3, i + 3) = sv2 * dt;
    }
    expect_near_matrix(kf.phi(), phi, 1e-6f);
    expect_near_matrix(kf.q(), q, 2e-6f);
}

// A larger step and the course's choice of zero position noise.
TEST(KalmanFilter, VanLoanZeroPositionNoiseLongStep) {
    const float dt = 0.5f;
    TargetFilter::StateVector w;
    w << 0.f, 0.f, 0.f, 1.f, 2.f, 0.5f;
    TargetFilter kf;
    kf.init(tracking::constant_velocity_f(), tracking::position_measurement_h(), dt, TargetFilter::StateVector::Zero(),
            TargetFilter::StateVector::Ones(), w);
    for (int i = 0; i < 3; ++i) {
        const float sv2 = w(i + 3) * w(i + 3);
        EXPECT_NEAR(kf.q()(i, i), sv2 * dt * dt * dt / 3.f, 1e-5f);
        EXPECT_NEAR(kf.q()(i, i + 3), sv2 * dt * dt / 2.f, 1e-5f);
        EXPECT_NEAR(kf.q()(i + 3, i + 3), sv2 * dt, 1e-5f);
        EXPECT_NEAR(kf.phi()(i, i + 3), dt, 1e-6f);
    }
}

// Prediction by hand for a 2-state model: dt = 1, no noise, P = I -> Phi P Phi^T = [[2,1],[1,1]].
TEST(KalmanFilter, PredictionByHand) {
    KalmanFilter<2, 1> kf;
    Eigen::Matrix2f f;
    f << 0.f, 1.f, 0.f, 0.f;
    Eigen::Matrix<float, 1, 2> h(1.f, 0.f);
    kf.init(f, h, 1.f, Eigen::Vector2f(1.f, 2.f), Eigen::Vector2f(1.f, 1.f), Eigen::Vector2f::Zero());
    kf.predict();
    EXPECT_NEAR(kf.state()(0), 3.f, 1e-6f);
    EXPECT_NEAR(kf.state()(1), 2.f, 1e-6f);
    EXPECT_NEAR(kf.covariance()(0, 0), 2.f, 1e-6f);
    EXPECT_NEAR(kf.covariance()(0, 1), 1.f, 1e-6f);
    EXPECT_NEAR(kf.covariance()(1, 1), 1.f, 1e-6f);
}

// Correction by hand: P = [[4,2],[2,3]], H = [1 0], R = 1, x = 0, z = 2.
// S = 5, K = (0.8, 0.4), x = (1.6, 0.8), P = (I - K H) P = [[0.8, 0.4], [0.4, 2.2]].
TEST(KalmanFilter, CorrectionByHand) {
    KalmanFilter<2, 1> kf;
    Eigen::Matrix2f f = Eigen::Matrix2f::Zero();
    Eigen::Matrix<float, 1, 2> h(1.f, 0.f);
    kf.init(f, h, 0.1f, Eigen::Vector2f::Zero(), Eigen::Vector2f(1.f, 1.f), Eigen::Vector2f::Zero());
    Eigen::Matrix2f p;
    p << 4.f, 2.f, 2.f, 3.f;
    kf.set_covariance(p);
    ASSERT_TRUE(kf.correct(Eigen::Matrix<float, 1, 1>(2.f), Eigen::Matrix<float, 1, 1>(1.f)));
    EXPECT_NEAR(kf.state()(0), 1.6f, 1e-6f);
    EXPECT_NEAR(kf.state()(1), 0.8f, 1e-6f);
    EXPECT_NEAR(kf.covariance()(0, 0), 0.8f, 1e-6f);
    EXPECT_NEAR(kf.covariance()(0, 1), 0.4f, 1e-6f);
    EXPECT_NEAR(kf.covariance()(1, 0), 0.4f, 1e-6f);
    EXPECT_NEAR(kf.covariance()(1, 1), 2.2f, 1e-6f);
    EXPECT_NEAR(kf.variances()(1), 2.2f, 1e-6f);
}

TEST(KalmanFilter, RefusesBadMeasurements) {
    TargetFilter kf;
    kf.init(tracking::constant_velocity_f(), tracking::position_measurement_h(), 0.02f,
            TargetFilter::StateVector::Zero(), TargetFilter::StateVector::Ones(), TargetFilter::StateVector::Zero());
    const TargetFilter::StateVector before = kf.state();
    Eigen::Vector3f z(1.f, NAN, 0.f);
    EXPECT_FALSE(kf.correct(z, Eigen::Matrix3f::Identity()));
    // A covariance that makes S indefinite (R = -2 I with P = I) is not a covariance.
    EXPECT_FALSE(kf.correct(Eigen::Vector3f(1.f, 1.f, 1.f), -2.f * Eigen::Matrix3f::Identity()));
    EXPECT_EQ(kf.state(), before);
    EXPECT_TRUE(kf.correct(Eigen::Vector3f(1.f, 1.f, 1.f), Eigen::Matrix3f::Identity()));
}

// The filter on a target moving at constant velocity, measured with noise at 2 Hz and predicted at
// 50 Hz: the velocity it never measures is recovered, and its variance is what it claims.
TEST(KalmanFilter, TracksConstantVelocityTarget) {
    std::mt19937 rng(42);
    std::normal_distribution<float> noise(0.f, 1.f);
    const float dt = 0.02f, sigma_z = 1.5f;
    TargetFilter::StateVector w;
    w << 0.f, 0.f, 0.f, 0.3f, 0.3f, 0.3f;
    TargetFilter::StateVector p0;
    p0 << 100.f, 100.f, 100.f, 25.f, 25.f, 25.f;
    TargetFilter kf;
    kf.init(tracking::constant_velocity_f(), tracking::position_measurement_h(), dt, TargetFilter::StateVector::Zero(),
            p0, w);
    const Eigen::Vector3f v(2.f, -1.f, 0.f), p_start(10.f, -50.f, 0.f);
    // A second method for the covariance: the same recursion per axis as scalar algebra in
    // double, with the closed-form Phi and Q (the covariance does not depend on the noise drawn).
    double pp = 100.0, pv = 0.0, vv = 25.0;
    const double qd = 0.09, h = dt;
    for (int k = 1; k <= 60 * 50; ++k) {
        kf.predict();
        const double npp = pp + 2 * h * pv + h * h * vv + qd * h * h * h / 3;
        const double npv = pv + h * vv + qd * h * h / 2;
        const double nvv = vv + qd * h;
        pp = npp, pv = npv, vv = nvv;
        if (k % 25 == 0) {
            const double s = pp + sigma_z * sigma_z;
            const double kp = pp / s, kv = pv / s;
            vv = vv - kv * pv;
            pv = pv - kp * pv;
            pp = pp - kp * pp;
            const Eigen::Vector3f truth = p_start + v * (k * dt);
            const Eigen::Vector3f z = truth + sigma_z * Eigen::Vector3f(noise(rng), noise(rng), noise(rng));
            ASSERT_TRUE(kf.correct(z, sigma_z * sigma_z * Eigen::Matrix3f::Identity()));
        }
    }
    const Eigen::Vector3f truth = p_start + v * (3000 * dt);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(kf.state()(i + 3), v(i), 4.f * std::sqrt(kf.variances()(i + 3)));
        EXPECT_NEAR(kf.state()(i), truth(i), 4.f * std::sqrt(kf.variances()(i)));
        EXPECT_NEAR(kf.variances()(i), pp, 1e-3 * pp);
        EXPECT_NEAR(kf.variances()(i + 3), vv, 1e-3 * vv);
        EXPECT_NEAR(kf.covariance()(i, i + 3), pv, 1e-3 * pv);
    }
}

TEST(NoiseChange, ComparesWithTolerance) {
    Eigen::Matrix<float, 3, 1> a(1.f, 2.f, 3.f);
    Eigen::Matrix<float, 3, 1> b = a;
    b(1) += 1e-7f;  // rounding-level difference: no change
    EXPECT_FALSE(tracking::noise_changed<3>(a, b, 1e-5f));
    b(1) = 2.1f;
    EXPECT_TRUE(tracking::noise_changed<3>(a, b, 1e-5f));
    b = a;
    b(2) = NAN;  // a broken value counts as a change (and is then refused by its range check)
    EXPECT_TRUE(tracking::noise_changed<3>(a, b, 1e-5f));
}
