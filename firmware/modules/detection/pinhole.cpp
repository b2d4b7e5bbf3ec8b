#include "firmware/modules/detection/pinhole.hpp"

#include <cmath>

#include "firmware/modules/detection/frames.hpp"

namespace detection {

float focal_length_px(float hfov_rad, float width_px) { return 0.5f * width_px / std::tan(0.5f * hfov_rad); }

CameraModel make_camera(float hfov_rad, float width_px, float height_px) {
    return CameraModel{focal_length_px(hfov_rad, width_px), width_px, height_px};
}

bool measurement_is_plausible(const ImageMeasurement& m) {
    const float values[] = {m.u_px, m.v_px, m.distance_m, m.var_u_px2, m.var_v_px2, m.var_distance_m2};
    for (float v : values) {
        if (!std::isfinite(v)) return false;
    }
    return m.distance_m > 0.f && m.var_u_px2 >= 0.f && m.var_v_px2 >= 0.f && m.var_distance_m2 >= 0.f;
}

PointEstimate image_to_camera(const CameraModel& camera, const ImageMeasurement& m) {
    const float x = m.u_px - 0.5f * camera.width_px;
    const float y = m.v_px - 0.5f * camera.height_px;
    const float f = camera.focal_px;
    const float l2 = x * x + y * y + f * f;
    const float l = std::sqrt(l2);
    const float s = m.distance_m / l;

    // The centring is an exact shift, so var(x) = var(u) and var(y) = var(v).
    const float var_x = m.var_u_px2;
    const float var_y = m.var_v_px2;
    const float d = m.distance_m;
    const float var_s = m.var_distance_m2 / l2 + d * d / (l2 * l2 * l2) * (x * x * var_x + y * y * var_y);

    PointEstimate out;
    out.position = Eigen::Vector3f(s * x, s * y, s * f);
    Eigen::Matrix3f& c = out.covariance;
    c(0, 0) = var_s * x * x + s * s * var_x;
    c(1, 1) = var_s * y * y + s * s * var_y;
    c(2, 2) = var_s * f * f;
    c(0, 1) = c(1, 0) = var_s * x * y;
    c(0, 2) = c(2, 0) = var_s * x * f;
    c(1, 2) = c(2, 1) = var_s * y * f;
    return out;
}

Eigen::Matrix3f camera_to_ned_rotation(const CameraPose& pose) {
    return pose.q_body_to_ned.normalized().toRotationMatrix() *
           gimbal_to_body(pose.gimbal_pitch_rad, pose.gimbal_yaw_rad) * camera_to_gimbal();
}

PointEstimate image_to_ned(const CameraModel& camera, const ImageMeasurement& m, const CameraPose& pose) {
    const PointEstimate cam = image_to_camera(camera, m);
    const Eigen::Matrix3f a = camera_to_ned_rotation(pose);
    PointEstimate out;
    out.position = a * cam.position + pose.vehicle_position_ned;
    out.covariance = a * cam.covariance * a.transpose();
    return out;
}

bool ned_to_image(const CameraModel& camera, const CameraPose& pose, const Eigen::Vector3f& target_ned,
                  float& u_px, float& v_px, float& distance_m) {
    const Eigen::Vector3f p = camera_to_ned_rotation(pose).transpose() * (target_ned - pose.vehicle_position_ned);
    if (p.z() <= 0.f) return false;
    u_px = camera.focal_px * p.x() / p.z() + 0.5f * camera.width_px;
    v_px = camera.focal_px * p.y() / p.z() + 0.5f * camera.height_px;
    distance_m = p.norm();
    return true;
}

}  // namespace detection
