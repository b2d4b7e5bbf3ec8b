#include "sim_host/can/sim_battery_node.hpp"

#include "drivers/cyphal_types/source_ts.hpp"

namespace simcan {

SimBatteryNode::SimBatteryNode(hal::CanBus& bus, const battery::CyphalBatteryConfig& config)
    : node_(bus, cyphal::NodeConfig::with_id(config.source_node_id)) {
    publication_ = node_.advertise(config.subject_id, "reg.udral.physics.electricity.SourceTs.0.1");
}

void SimBatteryNode::publish(const hal::BatterySample& s, uint64_t now_us) {
    uint8_t buf[cyphal::kSourceTsSize];
    if (node_.publish(publication_, buf, cyphal::serialize(s, buf, sizeof buf), now_us)) ++published_;
}

}  // namespace simcan
