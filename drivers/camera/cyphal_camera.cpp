#include "drivers/camera/cyphal_camera.hpp"

namespace camera {

cyphal::Detection to_message(const hal::CameraDetection& d) {
    cyphal::Detection m;
    m.timestamp_us = d.timestamp_us;
    m.u_px = d.u_px;
    m.v_px = d.v_px;
    m.distance_m = d.distance_m;
    m.var_u_px2 = d.var_u_px2;
    m.var_v_px2 = d.var_v_px2;
    m.var_distance_m2 = d.var_distance_m2;
    m.gimbal_pitch_rad = d.gimbal_pitch_rad;
    m.gimbal_yaw_rad = d.gimbal_yaw_rad;
    return m;
}

hal::CameraDetection from_message(const cyphal::Detection& m) {
    hal::CameraDetection d;
    d.timestamp_us = m.timestamp_us;
    d.u_px = m.u_px;
    d.v_px = m.v_px;
    d.distance_m = m.distance_m;
    d.var_u_px2 = m.var_u_px2;
    d.var_v_px2 = m.var_v_px2;
    d.var_distance_m2 = m.var_distance_m2;
    d.gimbal_pitch_rad = m.gimbal_pitch_rad;
    d.gimbal_yaw_rad = m.gimbal_yaw_rad;
    return d;
}

CyphalCamera::CyphalCamera(cyphal::Node& node, const CyphalCameraConfig& config) : config_(config) {
    subscribed_ = node.subscribe(config.subject_id, cyphal::Detection::kSize, "dronecourse.vision.Detection.1.0",
                                 &CyphalCamera::on_transfer, this);
}

void CyphalCamera::on_transfer(void* context, const cyphal::Transfer& t) {
    auto* self = static_cast<CyphalCamera*>(context);
    if (self->config_.source_node_id != CyphalCameraConfig::kAnySource &&
        t.source_node_id != self->config_.source_node_id) {
        ++self->ignored_sources_;
        return;
    }
    if (t.size < cyphal::Detection::kSize) {
        ++self->truncated_;
        return;
    }
    if (self->fresh_) ++self->overwritten_;
    self->latest_ = from_message(cyphal::deserialize_detection(t.payload, t.size));
    self->fresh_ = true;
    ++self->detections_;
}

bool CyphalCamera::read(hal::CameraDetection& out) {
    if (!fresh_) return false;
    out = latest_;
    fresh_ = false;
    return true;
}

}  // namespace camera
