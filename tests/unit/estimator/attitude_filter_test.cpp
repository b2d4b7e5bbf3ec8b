#include "firmware/modules/estimator/attitude_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr float kG = 9.80665f;

// Specific force a still IMU reads in body axes for attitude R (body -> NED).
Eigen::Vector3f still_accel(const Eigen::Matrix3f& r) { return r.transpose() * Eigen::Vector3f(0, 0, -kG); }

float angle_between(const Eigen::Quaternionf& a, const Eigen::Quaternionf& b) { return a.angularDistance(b); }

}  // namespace

TEST(AttitudeFilter, AlignLevelsFromOneSample) {
    Eigen::Quaternionf truth(Eigen::AngleAxisf(0.2f, Eigen::Vector3f::UnitY()) * Eigen::AngleAxisf(-0.3f, Eigen::Vector3f::UnitX()));
    estimator::AttitudeFilter f;
    f.align(still_accel(truth.toRotationMatrix()));
    EXPECT_LT(angle_between(f.attitude(), truth), 1e-5f);
}

TEST(AttitudeFilter, TiltErrorDecaysWithTheGainsTimeConstant) {
    // Truth rolled 0.3 rad, estimate starts level: with kp = 1/s the error falls as exp(-t).
    Eigen::Quaternionf truth(Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()));
    estimator::AttitudeFilter f;
    estimator::AttitudeFilter::Config c;
    c.ki = 0.f;
    f.configure(c);
    Eigen::Vector3f accel = still_accel(truth.toRotationMatrix());
    for (int k = 0; k < 250 * 3; ++k) f.update(Eigen::Vector3f::Zero(), accel, 0.004f, false);
    // After 3 s: 0.3 * exp(-3) = 0.0149 (small-angle: the error is sin, close to the angle here).
    EXPECT_NEAR(angle_between(f.attitude(), truth), 0.3f * std::exp(-3.f), 0.003f);
    for (int k = 0; k < 250 * 10; ++k) f.update(Eigen::Vector3f::Zero(), accel, 0.004f, false);
    EXPECT_LT(angle_between(f.attitude(), truth), 1e-4f);
}

TEST(AttitudeFilter, LearnsRollAndPitchGyroBias) {
    estimator::AttitudeFilter f;
    estimator::AttitudeFilter::Config c;
    c.ki = 0.05f;  // bias time constant kp/ki = 20 s
    f.configure(c);
    const Eigen::Vector3f bias(0.01f, -0.02f, 0.f);
    Eigen::Vector3f accel = still_accel(Eigen::Matrix3f::Identity());
    for (int k = 0; k < 250 * 120; ++k) f.update(bias, accel, 0.004f, false);
    EXPECT_NEAR(f.gyro_bias().x(), bias.x(), 1e-3f);
    EXPECT_NEAR(f.gyro_bias().y(), bias.y(), 1e-3f);
    EXPECT_LT(angle_between(f.attitude(), Eigen::Quaternionf::Identity()), 0.01f);
}

TEST(AttitudeFilter, RejectsAccelerometerDuringHardManoeuvres) {
    estimator::AttitudeFilter f;
    f.update(Eigen::Vector3f::Zero(), Eigen::Vector3f(15.f, 0.f, -9.8f), 0.004f, false);  // |f| far from g
    EXPECT_LT(angle_between(f.attitude(), Eigen::Quaternionf::Identity()), 1e-6f);
}

TEST(AttitudeFilter, AidedHeadingTurnsTheRightWay) {
    // The estimate's yaw is 0.4 rad short: the horizontal force it predicts is the true one turned
    // back by 0.4 rad; aiding turns the estimate forward until they agree.
    estimator::AttitudeFilter f;
    const float yaw_truth = 0.4f;
    const Eigen::Vector3f truth_force(2.f, 0.5f, -kG);
    Eigen::Vector3f accel = truth_force;  // body = NED at yaw 0: rotated below
    for (int k = 0; k < 250 * 60; ++k) {
        Eigen::Matrix3f truth = Eigen::AngleAxisf(yaw_truth, Eigen::Vector3f::UnitZ()).toRotationMatrix();
        accel = truth.transpose() * truth_force;
        if (k % 25 == 0) f.correct(f.attitude() * accel, truth_force, 0.1f);
        f.update(Eigen::Vector3f::Zero(), accel, 0.004f, true);
    }
    float yaw_est = f.attitude().toRotationMatrix().eulerAngles(2, 1, 0)[0];
    EXPECT_NEAR(yaw_est, yaw_truth, 0.01f);
    EXPECT_TRUE(f.heading_observable());
}

TEST(AttitudeFilter, AidedTiltStaysLevelWhileAccelerating) {
    // Sustained 2 m/s^2 forward: gravity-only correction would tilt the estimate by atan(2/g);
    // with the fix's acceleration as the reference it stays on the truth (level here).
    estimator::AttitudeFilter f;
    const Eigen::Vector3f force(2.f, 0.f, -kG);
    for (int k = 0; k < 250 * 30; ++k) {
        if (k % 25 == 0) f.correct(f.attitude() * force, force, 0.1f);
        f.update(Eigen::Vector3f::Zero(), force, 0.004f, true);
    }
    EXPECT_LT(f.attitude().angularDistance(Eigen::Quaternionf::Identity()), 0.005f);
    estimator::AttitudeFilter unaided;
    estimator::AttitudeFilter::Config c;
    c.accel_gate_m_s2 = 5.f;
    unaided.configure(c);
    for (int k = 0; k < 250 * 30; ++k) unaided.update(Eigen::Vector3f::Zero(), force, 0.004f, false);
    EXPECT_NEAR(unaided.attitude().angularDistance(Eigen::Quaternionf::Identity()), std::atan2(2.f, kG), 0.01f);
}

TEST(AttitudeFilter, NoHeadingCorrectionWithoutAcceleration) {
    estimator::AttitudeFilter f;
    const Eigen::Vector3f hover(0.f, 0.f, -kG);
    // A reference that differs only in a tiny horizontal part: heading is not observable.
    f.correct(Eigen::Vector3f(0.1f, 0.f, -kG), Eigen::Vector3f(0.f, 0.1f, -kG), 0.1f);
    EXPECT_FALSE(f.heading_observable());
    EXPECT_EQ(f.last_heading_error(), 0.f);
}
