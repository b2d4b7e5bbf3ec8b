#include "drivers/camera/cyphal_camera.hpp"

namespace camera {

CyphalCamera::CyphalCamera(cyphal::Node& node, const CyphalCameraConfig& config) : config_(config) {
    subscribed_ = node.subscribe(config.subject_id, cyphal::kDetectionSize, "dronecourse.vision.Detection.1.0",
                                 &CyphalCamera::on_transfer, this);
}

void CyphalCamera::on_transfer(void* context, const cyphal::Transfer& t) {
    auto* self = static_cast<CyphalCamera*>(context);
    if (self->config_.source_node_id != CyphalCameraConfig::kAnySource &&
        t.source_node_id != self->config_.source_node_id) {
        ++self->ignored_sources_;
        return;
    }
    if (t.size < cyphal::kDetectionSize) {
        ++self->truncated_;
        return;
    }
    if (self->fresh_) ++self->overwritten_;
    self->latest_ = cyphal::deserialize_detection(t.payload, t.size);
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
