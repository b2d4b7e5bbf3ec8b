#pragma once
#include <cmath>

#include "sim_host/world/frames.hpp"

namespace sim {

// Pinhole camera of the course (TP 3). Camera frame: x right, y down, z along the optical axis.
// Pixel u, v count from the image's top-left corner; the principal point is the image centre.
struct PinholeCamera {
    double hfov_rad = 1.0;
    double width_px = 640;
    double height_px = 480;

    double focal_px() const { return 0.5 * width_px / std::tan(0.5 * hfov_rad); }

    // False when the point is behind the camera or projects outside the image.
    bool project(const Vec3& p_cam, double& u, double& v) const {
        if (p_cam.z() <= 0) return false;
        const double f = focal_px();
        u = 0.5 * width_px + f * p_cam.x() / p_cam.z();
        v = 0.5 * height_px + f * p_cam.y() / p_cam.z();
        return u >= 0 && u <= width_px && v >= 0 && v <= height_px;
    }

    // The course's inverse: centred coordinates x, y, then the point at distance d on that ray.
    Vec3 unproject(double u, double v, double distance) const {
        const Vec3 ray(u - 0.5 * width_px, v - 0.5 * height_px, focal_px());
        return ray * (distance / ray.norm());
    }
};

// The camera frame seen from the gimbal frame (x forward along the optical axis, y right,
// z down): gimbal = (z_cam, x_cam, y_cam).
inline Mat3 gimbal_from_camera() {
    Mat3 m;
    m << 0, 0, 1, 1, 0, 0, 0, 1, 0;
    return m;
}

// Gimbal attitude in the body: yaw about body z, then pitch about the yawed y axis.
inline Mat3 body_from_gimbal(double pitch_rad, double yaw_rad) {
    return rotation_from_euler(0.0, pitch_rad, yaw_rad);
}

}  // namespace sim
