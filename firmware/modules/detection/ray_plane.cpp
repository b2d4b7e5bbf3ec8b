#include "firmware/modules/detection/ray_plane.hpp"

#include <Eigen/LU>
#include <cmath>

namespace detection {

namespace {
// A variance of zero would be an infinite weight; the floors are far below any real noise.
constexpr float kMinPixelVar = 1e-4f;
constexpr float kMinDistanceVar = 1e-6f;
constexpr float kMinPlaneVar = 1e-6f;
constexpr int kIterations = 4;
}  // namespace

bool intersect_with_plane(const CameraModel& camera, const ImageMeasurement& m, const CameraPose& pose,
                          float plane_down_m, float plane_var_m2, PointEstimate& out) {
    if (!std::isfinite(plane_down_m) || !std::isfinite(plane_var_m2) || !measurement_is_plausible(m)) return false;
    const Eigen::Matrix3f a = camera_to_ned_rotation(pose);  // camera -> NED
    const Eigen::Vector3f& c = pose.vehicle_position_ned;
    const float f = camera.focal_px;
    const float cx = 0.5f * camera.width_px, cy = 0.5f * camera.height_px;
    const float wu = 1.f / std::fmax(m.var_u_px2, kMinPixelVar);
    const float wv = 1.f / std::fmax(m.var_v_px2, kMinPixelVar);
    const float wd = 1.f / std::fmax(m.var_distance_m2, kMinDistanceVar);
    const float wz = 1.f / std::fmax(plane_var_m2, kMinPlaneVar);

    Eigen::Vector3f p = image_to_ned(camera, m, pose).position;
    Eigen::Matrix3f info = Eigen::Matrix3f::Zero();
    for (int it = 0; it < kIterations; ++it) {
        const Eigen::Vector3f q = a.transpose() * (p - c);  // camera frame: x right, y down, z forward
        const float range = q.norm();
        if (!(q.z() > 1e-3f) || !(range > 1e-3f)) return false;
        // Rows of the observation Jacobian with respect to the NED point.
        const float iz = 1.f / q.z();
        const Eigen::RowVector3f ju = (f * iz) * (Eigen::RowVector3f(1.f, 0.f, -q.x() * iz) * a.transpose());
        const Eigen::RowVector3f jv = (f * iz) * (Eigen::RowVector3f(0.f, 1.f, -q.y() * iz) * a.transpose());
        const Eigen::RowVector3f jd = (q.transpose() / range) * a.transpose();
        const Eigen::RowVector3f jz(0.f, 0.f, 1.f);
        const float ru = m.u_px - (f * q.x() * iz + cx);
        const float rv = m.v_px - (f * q.y() * iz + cy);
        const float rd = m.distance_m - range;
        const float rz = plane_down_m - p.z();
        info = wu * ju.transpose() * ju + wv * jv.transpose() * jv + wd * jd.transpose() * jd + wz * jz.transpose() * jz;
        const Eigen::Vector3f g = wu * ju.transpose() * ru + wv * jv.transpose() * rv + wd * jd.transpose() * rd +
                                  wz * jz.transpose() * rz;
        if (!(info.determinant() > 0.f)) return false;
        p += info.inverse() * g;
    }
    if (!p.allFinite()) return false;
    out.position = p;
    out.covariance = info.inverse();
    out.covariance = 0.5f * (out.covariance + out.covariance.transpose());
    return out.covariance.allFinite();
}

}  // namespace detection
