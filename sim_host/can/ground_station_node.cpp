#include "sim_host/can/ground_station_node.hpp"

namespace simcan {

GroundStationNode::GroundStationNode(hal::CanBus& bus, uint8_t node_id, uint8_t flight_controller_id,
                                     const telemetry::CyphalTelemetryConfig& subjects)
    : node_(bus, cyphal::NodeConfig::with_id(node_id)), flight_controller_id_(flight_controller_id) {
    node_.subscribe(subjects.target_subject_id, cyphal::TargetEstimate::kSize,
                    "dronecourse.tracking.TargetEstimate.1.0", &GroundStationNode::on_target, this);
}

void GroundStationNode::on_target(void* context, const cyphal::Transfer& t) {
    auto* self = static_cast<GroundStationNode*>(context);
    if (t.source_node_id != self->flight_controller_id_) return;
    self->target_ = cyphal::deserialize_target_estimate(t.payload, t.size);
    ++self->estimates_;
}

bool GroundStationNode::latest_target(cyphal::TargetEstimate& out) const {
    out = target_;
    return estimates_ > 0;
}

}  // namespace simcan
