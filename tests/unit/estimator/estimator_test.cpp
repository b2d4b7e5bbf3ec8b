#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "firmware/modules/estimator/attitude_filter.hpp"
#include "firmware/modules/estimator/position_filter.hpp"

using estimator::AttitudeFilter;
using estimator::PositionFilter;

namespace {
constexpr float kG = 9.80665f;

// Specific force an ideal accelerometer reads for attitude q and NED acceleration a.
Eigen::Vector3f specific_force(const Eigen::Quaternionf& q, const Eigen::Vector3f& a) {
    return q.conjugate() * (a - Eigen::Vector3f(0.f, 0.f, kG));
}
}  // namespace

TEST(AttitudeFilter, AlignsRollAndPitchAtRest) {
    const Eigen::Quaternionf truth(Eigen::AngleAxisf(0.2f, Eigen::Vector3f::UnitY()) *
                                   Eigen::AngleAxisf(-0.3f, Eigen::Vector3f::UnitX()));
    AttitudeFilter f;
    f.reset(specific_force(truth, Eigen::Vector3f::Zero()), 0.f);
    EXPECT_LT(f.attitude().angularDistance(truth), 1e-4f);
}

// A constant gyro bias on all axes while the vehicle flies circles (so yaw is observable through
// the horizontal acceleration): the filter learns the bias and settles within a degree. Yaw is
// seen only through a 2 m/s^2 horizontal acceleration, so that mode is slow (minutes).
TEST(AttitudeFilter, LearnsGyroBiasAndTracksManoeuvringAttitude) {
    std::mt19937 rng(11);
    std::normal_distribution<float> gyro_noise(0.f, 0.003f), accel_noise(0.f, 0.05f);
    const Eigen::Vector3f bias(0.02f, -0.015f, 0.01f);
    AttitudeFilter f;
    AttitudeFilter::Config cfg;
    f.configure(cfg);
    Eigen::Quaternionf q = Eigen::Quaternionf::Identity();
    f.reset(specific_force(q, Eigen::Vector3f::Zero()), 0.f);
    const float dt = 0.004f;
    float worst_late = 0.f;
    for (int k = 0; k < 250 * 300; ++k) {
        const float t = k * dt;
        // Body rates of a gentle wobble; NED acceleration of a 2 m/s^2 circle.
        const Eigen::Vector3f w(0.2f * std::sin(0.5f * t), 0.2f * std::cos(0.4f * t), 0.1f * std::sin(0.2f * t));
        const Eigen::Vector3f a_ned(2.f * std::cos(0.3f * t), 2.f * std::sin(0.3f * t), 0.f);
        q = (q * Eigen::Quaternionf(Eigen::AngleAxisf(w.norm() * dt, w.normalized()))).normalized();
        const Eigen::Vector3f gyro = w + bias + Eigen::Vector3f(gyro_noise(rng), gyro_noise(rng), gyro_noise(rng));
        const Eigen::Vector3f acc =
            specific_force(q, a_ned) + Eigen::Vector3f(accel_noise(rng), accel_noise(rng), accel_noise(rng));
        f.update(gyro, acc, a_ned, dt);
        if (t > 270.f) worst_late = std::fmax(worst_late, f.attitude().angularDistance(q));
    }
    EXPECT_LT((f.gyro_bias() - bias).norm(), 0.003f);
    EXPECT_LT(worst_late, 0.0175f);
}

// Position and velocity from a noisy 10 Hz fix and 250 Hz acceleration with a bias: the estimate
// follows an accelerating trajectory closer than the fix noise, without lag.
TEST(PositionFilter, FusesAccelerationAndFix) {
    std::mt19937 rng(5);
    std::normal_distribution<float> fix_noise(0.f, 0.3f), vel_noise(0.f, 0.1f);
    PositionFilter f;
    f.configure(PositionFilter::Config{});
    const Eigen::Vector3f accel_bias(0.1f, -0.05f, 0.08f);
    const float dt = 0.004f;
    double err2 = 0.0;
    float worst_v = 0.f;
    int n = 0;
    for (int k = 0; k < 250 * 60; ++k) {
        const float t = k * dt;
        const Eigen::Vector3f a(std::sin(0.5f * t), 0.5f * std::cos(0.3f * t), 0.2f * std::sin(t));
        const Eigen::Vector3f v(-2.f * std::cos(0.5f * t) + 2.f, (0.5f / 0.3f) * std::sin(0.3f * t), -0.2f * std::cos(t) + 0.2f);
        const Eigen::Vector3f p(-4.f * std::sin(0.5f * t) + 2.f * t, (0.5f / 0.09f) * (1.f - std::cos(0.3f * t)),
                                -0.2f * std::sin(t) + 0.2f * t);
        f.predict(a + accel_bias, dt);
        if (k % 25 == 0) {
            f.correct(p + Eigen::Vector3f(fix_noise(rng), fix_noise(rng), fix_noise(rng)),
                      v + Eigen::Vector3f(vel_noise(rng), vel_noise(rng), vel_noise(rng)), true);
        }
        if (t > 20.f) {
            err2 += (f.position() - p).squaredNorm();
            ++n;
            worst_v = std::fmax(worst_v, (f.velocity() - v).norm());
        }
    }
    // The fix alone would be 0.3 * sqrt(3) = 0.52 m rms off; the fused estimate is well inside it.
    EXPECT_LT(std::sqrt(err2 / n), 0.2f);
    EXPECT_LT(worst_v, 0.35f);
    EXPECT_LT((f.accel_bias() - accel_bias).norm(), 0.03f);
}
