#include "drivers/camera/cyphal_camera.hpp"

namespace camera {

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
    cyphal::Detection d = cyphal::deserialize_detection(t.payload, t.size);
    if (self->fresh_) ++self->overwritten_;
    hal::CameraDetection& out = self->latest_;
    out.timestamp_us = d.timestamp_us;
    out.u_px = d.u_px;
    out.v_px = d.v_px;
    out.distance_m = d.distance_m;
    out.var_u_px2 = d.var_u_px2;
    out.var_v_px2 = d.var_v_px2;
    out.var_distance_m2 = d.var_distance_m2;
    out.gimbal_pitch_rad = d.gimbal_pitch_rad;
    out.gimbal_yaw_rad = d.gimbal_yaw_rad;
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
