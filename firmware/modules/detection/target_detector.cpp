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
    msg::TargetPositionImage img;
    if (!image_.update(img)) return;
    const msg::VehicleLocalPosition& pos = position_.peek();
    const msg::VehicleAttitude& att = attitude_.peek();
    const ImageMeasurement m{img.u_px, img.v_px, img.distance_m, img.var_u_px2, img.var_v_px2, img.var_distance_m2};
    if (!position_.published() || !attitude_.published() || !pos.valid || !measurement_is_plausible(m) ||
        !std::isfinite(img.gimbal_pitch_rad) || !std::isfinite(img.gimbal_yaw_rad)) {
        ++rejected_;
        if (rejected_ == 1 || rejected_ % 100 == 0) DC_LOG_WARN("detection", "detections dropped: %lu", static_cast<unsigned long>(rejected_));
        return;
    }
    CameraPose pose;
    pose.q_body_to_ned = Eigen::Quaternionf(att.q[0], att.q[1], att.q[2], att.q[3]);
    pose.vehicle_position_ned = Eigen::Vector3f(pos.position_m[0], pos.position_m[1], pos.position_m[2]);
    pose.gimbal_pitch_rad = img.gimbal_pitch_rad;
    pose.gimbal_yaw_rad = img.gimbal_yaw_rad;
    const PointEstimate est = image_to_ned(camera_, m, pose);

    msg::TargetPositionNed out;
    out.timestamp_us = img.timestamp_us != 0 ? img.timestamp_us : clock_.now_us();
    for (int i = 0; i < 3; ++i) {
        out.position_m[i] = est.position(i);
        for (int j = 0; j < 3; ++j) out.covariance_m2[3 * i + j] = est.covariance(i, j);
    }
    out_.publish(out);
    ++published_;
}

}  // namespace detection
