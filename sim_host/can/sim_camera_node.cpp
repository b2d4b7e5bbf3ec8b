#include "sim_host/can/sim_camera_node.hpp"

#include "drivers/cyphal_types/detection.hpp"

namespace simcan {

SimCameraNode::SimCameraNode(hal::CanBus& bus, const camera::CyphalCameraConfig& subject)
    : node_(bus, cyphal::NodeConfig::with_id(subject.source_node_id)) {
    pub_ = node_.advertise(subject.subject_id, "dronecourse.vision.Detection.1.0");
}

void SimCameraNode::publish(const hal::CameraDetection& d, uint64_t now_us) {
    uint8_t buf[cyphal::kDetectionSize];
    if (node_.publish(pub_, buf, cyphal::serialize(d, buf, sizeof buf), now_us)) ++published_;
}

}  // namespace simcan
