#include "firmware/modules/control/attitude_controller.hpp"

#include <cmath>

namespace control {

Eigen::Quaternionf attitude_from_thrust(const Eigen::Vector3f& thrust_ned, float yaw_rad) {
    Eigen::Vector3f body_z = -thrust_ned;
    if (body_z.norm() < 1e-6f) body_z = Eigen::Vector3f::UnitZ();
    body_z.normalize();
    const Eigen::Vector3f y_c(-std::sin(yaw_rad), std::cos(yaw_rad), 0.f);
    Eigen::Vector3f body_x = y_c.cross(body_z);
    if (body_z.z() < 0.f) body_x = -body_x;  // upside-down thrust: keep the heading continuous
    if (body_x.norm() < 1e-6f) body_x = Eigen::Vector3f::UnitX();
    body_x.normalize();
    const Eigen::Vector3f body_y = body_z.cross(body_x);
    Eigen::Matrix3f r;
    r.col(0) = body_x;
    r.col(1) = body_y;
    r.col(2) = body_z;
    return Eigen::Quaternionf(r).normalized();
}

Eigen::Vector3f AttitudeController::update(const Eigen::Quaternionf& q, const Eigen::Quaternionf& q_setpoint) const {
    Eigen::Quaternionf e = q.conjugate() * q_setpoint;  // rotation from estimate to setpoint, body frame
    if (e.w() < 0.f) e.coeffs() = -e.coeffs();          // shortest way round
    const Eigen::Vector3f rates = (2.f * e.vec()).cwiseProduct(kp_);
    return rates.cwiseMax(-rate_limit_).cwiseMin(rate_limit_);
}

float yaw_of(const Eigen::Quaternionf& q) {
    const Eigen::Matrix3f r = q.toRotationMatrix();
    return std::atan2(r(1, 0), r(0, 0));
}

}  // namespace control
