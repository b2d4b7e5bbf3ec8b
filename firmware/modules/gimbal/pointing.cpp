#include "firmware/modules/gimbal/pointing.hpp"

#include <cmath>

#include "firmware/core/angles.hpp"

namespace gimbal {

namespace {

float angle_between(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    // atan2 of |a x b| and a.b stays accurate near 0 and pi, where acos does not.
    return std::atan2(a.cross(b).norm(), a.dot(b));
}
}  // namespace

GimbalAngles point_at(const Eigen::Vector3f& target_direction_ned, const Eigen::Quaternionf& q_body_to_ned,
                      float previous_yaw_rad) {
    const Eigen::Matrix3f r = q_body_to_ned.normalized().toRotationMatrix();
    const Eigen::Vector3f y_axis = r.col(1);
    const Eigen::Vector3f z_axis = r.col(2);
    const Eigen::Vector3f& t = target_direction_ned;

    GimbalAngles out;
    out.pitch_rad = angle_between(z_axis, t) - core::kHalfPi;

    const Eigen::Vector3f n = z_axis.cross(t);
    if (n.norm() <= 1e-6f * t.norm()) {
        out.yaw_rad = previous_yaw_rad;
        out.yaw_defined = false;
        return out;
    }
    // Rotating Y about Z by yaw gives n's direction, so sin(yaw) is (Y x n).Z, cos(yaw) is Y.n.
    out.yaw_rad = std::atan2(y_axis.cross(n).dot(z_axis), y_axis.dot(n));
    return out;
}

}  // namespace gimbal
