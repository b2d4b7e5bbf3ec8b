#include "firmware/modules/gimbal/yaw_hold.hpp"

#include <cmath>

#include "firmware/core/angles.hpp"

namespace gimbal {

GimbalAngles YawHold::choose(const Eigen::Vector3f& direction_ned, const Eigen::Quaternionf& q_body_to_ned,
                             const GimbalAngles& direct, float current_yaw_rad) {
    const float off_nadir = direct.pitch_rad + core::kHalfPi;  // 0 straight down, pi/2 at the horizon
    if (off_nadir < config_.hold_rad) holding_ = true;
    else if (off_nadir > config_.release_rad) holding_ = false;
    if (!holding_) return direct;

    // Target in the body frame; the held yaw plane holds the body z axis and the horizontal
    // body direction e at azimuth current_yaw. Pitch 0 looks along e, -pi/2 straight down.
    const Eigen::Vector3f d = q_body_to_ned.normalized().conjugate() * direction_ned;
    const float along = d.x() * std::cos(current_yaw_rad) + d.y() * std::sin(current_yaw_rad);
    GimbalAngles out;
    out.yaw_rad = current_yaw_rad;
    out.pitch_rad = -std::atan2(d.z(), along);  // below -pi/2 when the target is behind: clamped
    out.yaw_defined = direct.yaw_defined;
    return out;
}

}  // namespace gimbal
