#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace control {

// The attitude that gives a thrust vector: body z along -thrust, heading from yaw (PX4's
// bodyzToAttitude construction). Thrust is in NED, normalised; the collective is its norm.
Eigen::Quaternionf attitude_from_thrust(const Eigen::Vector3f& thrust_ned, float yaw_rad);

// Quaternion P controller: rate setpoint from the shortest rotation between the estimate and the
// setpoint, per-axis gains, rates limited.
class AttitudeController {
public:
    void set_gains(const Eigen::Vector3f& kp) { kp_ = kp; }
    void set_rate_limits(const Eigen::Vector3f& limits) { rate_limit_ = limits; }
    Eigen::Vector3f update(const Eigen::Quaternionf& q, const Eigen::Quaternionf& q_setpoint) const;

private:
    Eigen::Vector3f kp_ = Eigen::Vector3f(6.5f, 6.5f, 2.0f);
    Eigen::Vector3f rate_limit_ = Eigen::Vector3f(3.5f, 3.5f, 1.5f);
};

// Yaw (heading) of a body->NED quaternion.
float yaw_of(const Eigen::Quaternionf& q);

}  // namespace control
