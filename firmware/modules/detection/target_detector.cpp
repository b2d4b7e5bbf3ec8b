#include "firmware/modules/detection/target_detector.hpp"

#include "firmware/core/log.hpp"

namespace detection {

namespace {
const core::ParamDef kParams[] = {
    {"CAM_HFOV", core::ParamType::Float, 1.0f, 0.1f, 3.f, "rad", "camera horizontal field of view"},
    {"CAM_WIDTH", core::ParamType::Float, 640.f, 16.f, 8192.f, "px", "image width"},
    {"CAM_HEIGHT", core::ParamType::Float, 480.f, 16.f, 8192.f, "px", "image height"},
};
}  // namespace

TargetDetector::TargetDetector(const core::Topic<msg::TargetPositionImage>& image,
                               const core::Topic<msg::VehicleAttitude>& attitude,
                               const core::Topic<msg::VehicleLocalPosition>& position,
                               core::Topic<msg::TargetPositionNed>& out, core::ParamRegistry& params,
                               const hal::Clock& clock)
    : image_(image), attitude_(attitude), position_(position), out_(out), registry_(params), clock_(clock) {}

bool TargetDetector::init() { return table_.add(registry_, kParams, handles_); }

void TargetDetector::update() {
    if (table_.changed()) camera_ = make_camera(table_.f(handles_[0]), table_.f(handles_[1]), table_.f(handles_[2]));
    record_pose();
    msg::TargetPositionImage img;
    if (!image_.update(img)) return;
    const ImageMeasurement m{img.u_px, img.v_px, img.distance_m, img.var_u_px2, img.var_v_px2, img.var_distance_m2};
    const uint64_t exposure_us = img.timestamp_us != 0 ? img.timestamp_us : clock_.now_us();
    PoseHistory::Pose at_exposure;
    if (!measurement_is_plausible(m) || !std::isfinite(img.gimbal_pitch_rad) || !std::isfinite(img.gimbal_yaw_rad) ||
        !history_.at(exposure_us, at_exposure)) {
        // Implausible, before the vehicle had a pose, or older than the pose history reaches.
        ++rejected_;
        if (rejected_ == 1 || rejected_ % 100 == 0) DC_LOG_WARN("detection", "detections dropped: %lu", static_cast<unsigned long>(rejected_));
        return;
    }
    CameraPose pose;
    pose.q_body_to_ned = at_exposure.q_body_to_ned;
    pose.vehicle_position_ned = at_exposure.position_ned;
    pose.gimbal_pitch_rad = img.gimbal_pitch_rad;
    pose.gimbal_yaw_rad = img.gimbal_yaw_rad;
    const PointEstimate est = image_to_ned(camera_, m, pose);

    msg::TargetPositionNed out;
    out.timestamp_us = exposure_us;
    for (int i = 0; i < 3; ++i) {
        out.position_m[i] = est.position(i);
        for (int j = 0; j < 3; ++j) out.covariance_m2[3 * i + j] = est.covariance(i, j);
    }
    out_.publish(out);
    ++published_;
}

void TargetDetector::record_pose() {
    if (!position_.published() || !attitude_.published()) return;
    const msg::VehicleLocalPosition& pos = position_.peek();
    const msg::VehicleAttitude& att = attitude_.peek();
    if (!pos.valid) return;
    PoseHistory::Pose p;
    // The estimate's own instant when it has one, else now (the estimator publishes every tick).
    p.time_us = att.timestamp_us != 0 ? att.timestamp_us : clock_.now_us();
    p.q_body_to_ned = Eigen::Quaternionf(att.q[0], att.q[1], att.q[2], att.q[3]).normalized();
    p.position_ned = Eigen::Vector3f(pos.position_m[0], pos.position_m[1], pos.position_m[2]);
    if (p.q_body_to_ned.coeffs().allFinite() && p.position_ned.allFinite()) history_.push(p);
}

}  // namespace detection
