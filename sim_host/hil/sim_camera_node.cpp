#include "sim_host/hil/sim_camera_node.hpp"

#include "drivers/cyphal_types/detection.hpp"

namespace simhil {

SimCameraNode::SimCameraNode(hal::CanBus& bus, const camera::CyphalCameraConfig& subject)
    : node_(bus, cyphal::NodeConfig::with_id(subject.source_node_id)) {
    pub_ = node_.advertise(subject.subject_id, "dronecourse.vision.Detection.1.0");
}

void SimCameraNode::publish(const hal::CameraDetection& d, uint64_t now_us) {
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
    uint8_t buf[cyphal::Detection::kSize];
    if (node_.publish(pub_, buf, cyphal::serialize(m, buf, sizeof buf), now_us)) ++published_;
}

}  // namespace simhil
