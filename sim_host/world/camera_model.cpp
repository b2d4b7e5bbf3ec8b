#include "sim_host/world/camera_model.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

CameraModel::CameraModel(const CameraConfig& config, Rng& rng)
    : config_(config),
      pinhole_{config.hfov_rad, config.width_px, config.height_px},
      rng_(rng),
      schedule_(config.rate_hz),
      delay_us_(static_cast<uint64_t>(std::llround(std::max(0.0, config.delay_s) * 1e6))) {}

bool CameraModel::observe(const Vec3& vehicle_position_ned, const Mat3& vehicle_attitude,
                          double gimbal_pitch, double gimbal_yaw, const Vec3& target_ned,
                          double& u, double& v, double& distance) const {
    const Mat3 ned_from_camera =
        vehicle_attitude * body_from_gimbal(gimbal_pitch, gimbal_yaw) * gimbal_from_camera();
    const Vec3 p_cam = ned_from_camera.transpose() * (target_ned - vehicle_position_ned);
    distance = p_cam.norm();
    if (distance < config_.min_range_m || distance > config_.max_range_m) return false;
    return pinhole_.project(p_cam, u, v);
}

bool CameraModel::step(uint64_t now_us, const Vec3& vehicle_position_ned,
                       const Mat3& vehicle_attitude, double gimbal_pitch, double gimbal_yaw,
                       const Vec3& target_ned, hal::CameraDetection& out) {
    if (schedule_.due(now_us)) {
        ++captures_;
        hal::CameraDetection det;
        bool detected = capture(now_us, vehicle_position_ned, vehicle_attitude, gimbal_pitch, gimbal_yaw, target_ned, det);
        const CameraFaults& faults = config_.faults;
        // Fault draws after the capture's own, one each and only when their rate is set.
        if (faults.miss_rate > 0.0 && rng_.uniform01() < faults.miss_rate && detected) {
            detected = false;
            ++missed_;
        }
        if (faults.false_rate > 0.0 && rng_.uniform01() < faults.false_rate) {
            const Mat3 ned_from_camera =
                vehicle_attitude * body_from_gimbal(gimbal_pitch, gimbal_yaw) * gimbal_from_camera();
            det = false_detection(now_us, vehicle_position_ned, ned_from_camera, gimbal_pitch, gimbal_yaw);
            detected = true;
            ++false_detections_;
        }
        if (detected) pending_.push(now_us + delay_us_, det);
    }
    return pending_.pop_due(now_us, out);
}

hal::CameraDetection CameraModel::false_detection(uint64_t now_us, const Vec3& vehicle_position_ned,
                                                  const Mat3& ned_from_camera, double gimbal_pitch, double gimbal_yaw) {
    const double u = rng_.uniform(0.0, config_.width_px);
    const double v = rng_.uniform(0.0, config_.height_px);
    const double range_draw = rng_.uniform(config_.min_range_m, config_.max_range_m);
    // Where the pixel's ray meets the ground (NED z = 0), if ahead and within range.
    const Vec3 ray_ned = ned_from_camera * pinhole_.unproject(u, v, 1.0);
    double distance = range_draw;
    if (ray_ned.z() > 1e-9) {
        const double to_ground = -vehicle_position_ned.z() / ray_ned.z();
        if (to_ground >= config_.min_range_m && to_ground <= config_.max_range_m) distance = to_ground;
    }
    const double sigma_d = config_.distance_noise * distance;
    hal::CameraDetection out;
    out.timestamp_us = now_us;
    out.u_px = static_cast<float>(u);
    out.v_px = static_cast<float>(v);
    out.distance_m = static_cast<float>(distance);
    // Reported as any detection is: the pipeline does not know it is false.
    out.var_u_px2 = static_cast<float>(config_.pixel_noise_px * config_.pixel_noise_px);
    out.var_v_px2 = out.var_u_px2;
    out.var_distance_m2 = static_cast<float>(sigma_d * sigma_d);
    out.gimbal_pitch_rad = static_cast<float>(gimbal_pitch);
    out.gimbal_yaw_rad = static_cast<float>(gimbal_yaw);
    return out;
}

bool CameraModel::capture(uint64_t now_us, const Vec3& vehicle_position_ned, const Mat3& vehicle_attitude,
                          double gimbal_pitch, double gimbal_yaw, const Vec3& target_ned,
                          hal::CameraDetection& out) {
    double u = 0, v = 0, d = 0;
    if (!observe(vehicle_position_ned, vehicle_attitude, gimbal_pitch, gimbal_yaw, target_ned, u,
                 v, d))
        return false;
    const double sigma_d = config_.distance_noise * d;
    out.timestamp_us = now_us;
    out.u_px = static_cast<float>(rng_.gaussian(u, config_.pixel_noise_px));
    out.v_px = static_cast<float>(rng_.gaussian(v, config_.pixel_noise_px));
    out.distance_m = static_cast<float>(rng_.gaussian(d, sigma_d));
    out.var_u_px2 = static_cast<float>(config_.pixel_noise_px * config_.pixel_noise_px);
    out.var_v_px2 = out.var_u_px2;
    out.var_distance_m2 = static_cast<float>(sigma_d * sigma_d);
    out.gimbal_pitch_rad = static_cast<float>(gimbal_pitch);
    out.gimbal_yaw_rad = static_cast<float>(gimbal_yaw);
    return true;
}

}  // namespace sim
