#include "firmware/modules/estimator/attitude_filter.hpp"

#include <cmath>

namespace estimator {
namespace {

constexpr float kGravity = 9.80665f;

Eigen::Vector3f clamp(const Eigen::Vector3f& v, float limit) {
    return v.cwiseMax(Eigen::Vector3f::Constant(-limit)).cwiseMin(Eigen::Vector3f::Constant(limit));
}

}  // namespace

void AttitudeFilter::align(const Eigen::Vector3f& accel, float yaw_rad) {
    // At rest the accelerometer reads -g along NED down, expressed in body axes.
    Eigen::Vector3f down_body = -accel.normalized();
    float roll = std::atan2(down_body.y(), down_body.z());
    float pitch = std::asin(std::fmax(-1.f, std::fmin(1.f, -down_body.x())));
    q_ = Eigen::AngleAxisf(yaw_rad, Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitY()) *
         Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitX());
    q_.normalize();
}

void AttitudeFilter::update(const Eigen::Vector3f& gyro, const Eigen::Vector3f& accel, float dt, bool aided) {
    Eigen::Vector3f correction = Eigen::Vector3f::Zero();
    if (aided) {
        correction = q_.conjugate() * aiding_rate_ned_;
    } else {
        float norm = accel.norm();
        if (norm > 1e-3f && std::fabs(norm - kGravity) < config_.accel_gate_m_s2) {
            // Measured down (against the specific force) versus the estimate's down, in body.
            Eigen::Vector3f measured = -accel / norm;
            Eigen::Vector3f estimated = q_.conjugate() * Eigen::Vector3f::UnitZ();
            Eigen::Vector3f error = measured.cross(estimated);
            correction = config_.kp * error;
            bias_ -= config_.ki * error * dt;
            bias_.z() += config_.ki * error.z() * dt;  // gravity says nothing about heading
        }
    }
    bias_ = clamp(bias_, config_.bias_limit_rad_s);
    rates_ = gyro - bias_;
    Eigen::Vector3f omega = rates_ + correction;
    float angle = omega.norm() * dt;
    if (angle > 1e-9f) {
        q_ = q_ * Eigen::Quaternionf(Eigen::AngleAxisf(angle, omega.normalized()));
        q_.normalize();
    }
}

void AttitudeFilter::correct(const Eigen::Vector3f& predicted, const Eigen::Vector3f& reference, float dt) {
    if (!predicted.allFinite() || !reference.allFinite() || predicted.norm() < 1e-3f || reference.norm() < 1e-3f) {
        aiding_rate_ned_.setZero();
        return;
    }
    // Heading: the angle from the predicted horizontal force to the reference one, when there is
    // enough horizontal acceleration to see it.
    Eigen::Vector2f ph = predicted.head<2>(), rh = reference.head<2>();
    heading_observable_ = ph.norm() >= config_.heading_min_accel_m_s2 && rh.norm() >= config_.heading_min_accel_m_s2;
    heading_error_ = heading_observable_ ? std::atan2(ph.x() * rh.y() - ph.y() * rh.x(), ph.dot(rh)) : 0.f;

    // Tilt, from what is left once the heading error is taken out: turning the estimate by a
    // small rotation d (NED) moves its prediction p to p + d x p, so d along p x r brings p
    // towards r. Only the horizontal axes: heading has its own gain.
    Eigen::Vector3f p = Eigen::AngleAxisf(heading_error_, Eigen::Vector3f::UnitZ()) * predicted;
    Eigen::Vector3f tilt = p.normalized().cross(reference.normalized());
    tilt.z() = 0.f;
    Eigen::Vector3f rate = config_.kp * tilt;
    rate.z() = config_.heading_kp * heading_error_;
    aiding_rate_ned_ = rate;

    // Bias learning, in body axes: the part of the correction that persists is a gyro bias.
    Eigen::Vector3f integral_ned(config_.ki * tilt.x(), config_.ki * tilt.y(), config_.heading_ki * heading_error_);
    bias_ -= (q_.conjugate() * integral_ned) * dt;
}

}  // namespace estimator
