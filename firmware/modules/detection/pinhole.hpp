#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace detection {

// Pinhole camera: focal length from the horizontal field of view and the image width,
// f = (w / 2) / tan(hfov / 2).
float focal_length_px(float hfov_rad, float width_px);

struct CameraModel {
    float focal_px = 0.f;
    float width_px = 0.f;
    float height_px = 0.f;
};

CameraModel make_camera(float hfov_rad, float width_px, float height_px);

// One detection: pixel coordinates from the top-left corner and the distance from the
// projection centre, with their noise variances.
struct ImageMeasurement {
    float u_px = 0.f;
    float v_px = 0.f;
    float distance_m = 0.f;
    float var_u_px2 = 0.f;
    float var_v_px2 = 0.f;
    float var_distance_m2 = 0.f;
};

struct PointEstimate {
    Eigen::Vector3f position = Eigen::Vector3f::Zero();
    Eigen::Matrix3f covariance = Eigen::Matrix3f::Zero();
};

// Where the vehicle and its camera are when the image was taken.
struct CameraPose {
    Eigen::Quaternionf q_body_to_ned = Eigen::Quaternionf::Identity();
    Eigen::Vector3f vehicle_position_ned = Eigen::Vector3f::Zero();
    float gimbal_pitch_rad = 0.f;
    float gimbal_yaw_rad = 0.f;
};

// False for a measurement that cannot come from a real detection: non-finite numbers, a
// distance that is not positive, a negative variance.
bool measurement_is_plausible(const ImageMeasurement& m);

// Image -> centred image -> camera frame, with the covariance of (X, Y, Z) from the course's
// rules: the variance of a product (eq. 3.1, independent factors), the scale variance (eq. 3.2)
// for s = d / l, l = sqrt(x^2 + y^2 + f^2). X, Y and Z all share the one scale s, so their
// cross-covariances s-variance * (x y, x f, y f) are kept: dropping them would misstate the
// covariance as soon as it is rotated out of the camera axes.
PointEstimate image_to_camera(const CameraModel& camera, const ImageMeasurement& m);

// The whole chain to local NED: Sigma_ned = A Sigma_cam A^T (eq. 3.4) with
// A = R_body->ned R_gimbal->body R_camera->gimbal, the attitude taken as exact.
Eigen::Matrix3f camera_to_ned_rotation(const CameraPose& pose);
PointEstimate image_to_ned(const CameraModel& camera, const ImageMeasurement& m, const CameraPose& pose);

// The inverse: where a point in NED appears in the image. False when it is behind the camera.
bool ned_to_image(const CameraModel& camera, const CameraPose& pose, const Eigen::Vector3f& target_ned,
                  float& u_px, float& v_px, float& distance_m);

}  // namespace detection
