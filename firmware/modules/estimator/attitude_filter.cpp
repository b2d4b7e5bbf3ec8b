#include "firmware/modules/estimator/attitude_filter.hpp"

#include <cmath>

namespace estimator {

namespace {
constexpr float kGravity = 9.80665f;
}

void AttitudeFilter::reset(const Eigen::Vector3f& accel_body, float yaw_rad) {
    // At rest f = R^T (0, 0, -g), so "down" seen in the body is d = -f / |f|
    // = (-sin(pitch), sin(roll) cos(pitch), cos(roll) cos(pitch)).
    const Eigen::Vector3f d = -accel_body.normalized();
    const float roll = std::atan2(d.y(), d.z());
    const float pitch = std::asin(std::fmax(-1.f, std::fmin(1.f, -d.x())));
    q_ = Eigen::AngleAxisf(yaw_rad, Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitY()) *
         Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitX());
    q_.normalize();
    bias_.setZero();
    initialised_ = true;
}

void AttitudeFilter::update(const Eigen::Vector3f& gyro, const Eigen::Vector3f& accel,
                            const Eigen::Vector3f& accel_ned, float dt) {
    if (!initialised_) reset(accel, 0.f);
    Eigen::Vector3f correction = Eigen::Vector3f::Zero();
    const float norm = accel.norm();
    // Trust the accelerometer only near 1 g of specific force difference from the reference.
    const Eigen::Vector3f f_ned_expected = accel_ned - Eigen::Vector3f(0.f, 0.f, kGravity);
    if (norm > 0.3f * kGravity && norm < 3.f * kGravity && f_ned_expected.norm() > 0.3f * kGravity) {
        const Eigen::Vector3f measured = accel / norm;
        const Eigen::Vector3f expected = q_.conjugate() * f_ned_expected.normalized();
        correction = measured.cross(expected);
        bias_ -= config_.ki * correction * dt;
        bias_ = bias_.cwiseMax(-config_.max_bias).cwiseMin(config_.max_bias);
    }
    rates_ = gyro - bias_;
    const Eigen::Vector3f w = rates_ + config_.kp * correction;
    const float angle = w.norm() * dt;
    if (angle > 0.f) q_ = q_ * Eigen::Quaternionf(Eigen::AngleAxisf(angle, w.normalized()));
    q_.normalize();
}

}  // namespace estimator
