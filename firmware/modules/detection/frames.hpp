#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace detection {

// Rotation taking a vector from the camera's optical frame (x right, y down, z forward, the
// computer-vision convention) to the gimbal frame (NED axes of a forward-looking camera:
// x forward, y right, z down).
inline Eigen::Matrix3f camera_to_gimbal() {
    Eigen::Matrix3f r;
    r << 0.f, 0.f, 1.f,  //
        1.f, 0.f, 0.f,   //
        0.f, 1.f, 0.f;
    return r;
}

// The gimbal turns by yaw about body z, then by pitch about the yawed y axis (intrinsic Z-Y'),
// so a vector in the gimbal frame reaches the body frame as Rz(yaw) Ry(pitch) v.
inline Eigen::Matrix3f gimbal_to_body(float pitch_rad, float yaw_rad) {
    return (Eigen::AngleAxisf(yaw_rad, Eigen::Vector3f::UnitZ()) *
            Eigen::AngleAxisf(pitch_rad, Eigen::Vector3f::UnitY()))
        .toRotationMatrix();
}

// The camera's optical axis expressed in the body frame.
inline Eigen::Vector3f camera_axis_body(float pitch_rad, float yaw_rad) {
    return gimbal_to_body(pitch_rad, yaw_rad) * Eigen::Vector3f::UnitX();
}

}  // namespace detection
