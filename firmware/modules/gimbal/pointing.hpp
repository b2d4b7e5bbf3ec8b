#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gimbal {

struct GimbalAngles {
    float pitch_rad = 0.f;
    float yaw_rad = 0.f;
    bool yaw_defined = true;  // false when the target is on the body z axis (any yaw works)
};

// The course's construction (eq. 5.1, 5.2), in local NED: T is the direction to the target,
// Z and Y the body axes. Pitch comes from the angle between Z and T; yaw is the signed angle
// from Y to the normal n = Z x T of the plane through Z and T. The HAL's pitch is right-handed
// about y (-pi/2 looks down), so pitch = angle(Z, T) - pi/2, the course's value with that sign.
// previous_yaw is kept when the yaw is undefined.
GimbalAngles point_at(const Eigen::Vector3f& target_direction_ned, const Eigen::Quaternionf& q_body_to_ned,
                      float previous_yaw_rad);

}  // namespace gimbal
