#pragma once
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace estimator {

constexpr float kGravity = 9.80665f;

// One IMU interval as the filter consumes it: the angle turned and the velocity gained in the
// body frame (FRD) over dt, ending at time_us. A sample of mean rate and mean specific force
// gives delta = mean * dt.
struct ImuDelta {
    uint64_t time_us = 0;
    float dt = 0.f;
    Eigen::Vector3f delta_angle = Eigen::Vector3f::Zero();
    Eigen::Vector3f delta_velocity = Eigen::Vector3f::Zero();
    // The accelerometer reached its range during the interval: delta_velocity is short by an
    // unknown amount (a hard touchdown is 0.7 m/s in 2 ms, 35 g).
    bool clipped = false;
    // Samples lost before this one (a CAN transfer dropped): their specific force is unknown,
    // and on contact with a surface one sample can carry half a metre per second ...
    uint8_t lost = 0;
    // ... which is possible only near one (the sonar sees it close, or the vehicle is landing).
    bool near_surface = false;
};

// The nominal state of the navigation filter: attitude (body FRD -> NED), velocity and position
// in NED, gyro and accelerometer biases (body).
struct NavState {
    uint64_t time_us = 0;
    Eigen::Quaternionf q = Eigen::Quaternionf::Identity();
    Eigen::Vector3f velocity = Eigen::Vector3f::Zero();
    Eigen::Vector3f position = Eigen::Vector3f::Zero();
    Eigen::Vector3f gyro_bias = Eigen::Vector3f::Zero();
    Eigen::Vector3f accel_bias = Eigen::Vector3f::Zero();
};

// The rotation exp(v) of a rotation vector, exact for any angle (a series near zero, where the
// axis is undefined).
inline Eigen::Quaternionf rotation_vector_to_quaternion(const Eigen::Vector3f& v) {
    const float angle = v.norm();
    if (angle < 1e-6f) return Eigen::Quaternionf(1.f, 0.5f * v.x(), 0.5f * v.y(), 0.5f * v.z()).normalized();
    const float s = std::sin(0.5f * angle) / angle;
    return Eigen::Quaternionf(std::cos(0.5f * angle), s * v.x(), s * v.y(), s * v.z());
}

// Strapdown step: the attitude turns by the bias-corrected delta angle; the delta velocity is
// rotated with the mid-interval attitude (the first-order sculling term for a sample that is a
// mean over its interval), gravity added, and position integrated with the mean velocity. The
// filter and its output predictor both advance with this one function, so the same samples give
// the same state bit for bit.
inline Eigen::Vector3f propagate(NavState& s, const ImuDelta& d) {
    const Eigen::Vector3f dtheta = d.delta_angle - s.gyro_bias * d.dt;
    const Eigen::Vector3f dvel_body = d.delta_velocity - s.accel_bias * d.dt;
    const Eigen::Quaternionf half = s.q * rotation_vector_to_quaternion(0.5f * dtheta);
    Eigen::Vector3f dvel_ned = half * dvel_body + Eigen::Vector3f(0.f, 0.f, kGravity * d.dt);
    s.q = (s.q * rotation_vector_to_quaternion(dtheta)).normalized();
    s.position += (s.velocity + 0.5f * dvel_ned) * d.dt;
    s.velocity += dvel_ned;
    s.time_us = d.time_us;
    return dvel_ned;
}

}  // namespace estimator
