#include "drivers/can_network/can_network_config.hpp"

namespace can_network {
namespace {

int32_t get(const core::ParamRegistry& r, const char* name) { return r.get_int(r.find(name)); }

}  // namespace

CanNetworkConfig read_can_network_config(const core::ParamRegistry& r) {
    CanNetworkConfig c;
    c.node.node_id = static_cast<uint8_t>(get(r, "CAN_NODE_ID"));
    c.sonar.source_node_id = static_cast<uint8_t>(get(r, "CAN_SONAR_NODE"));
    c.sonar.subject_id = static_cast<uint16_t>(get(r, "CAN_SONAR_SUBJ"));
    c.sonar.timeout_us = static_cast<uint64_t>(get(r, "CAN_SONAR_TMO_MS")) * 1000u;
    c.sonar.min_range_m = r.get_float(r.find("CAN_SONAR_MIN_M"));
    c.sonar.max_range_m = r.get_float(r.find("CAN_SONAR_MAX_M"));
    c.gimbal.source_node_id = static_cast<uint8_t>(get(r, "CAN_GMBL_NODE"));
    c.gimbal.command_subject_id = static_cast<uint16_t>(get(r, "CAN_GMB_CMD_SUBJ"));
    c.gimbal.status_subject_id = static_cast<uint16_t>(get(r, "CAN_GMB_ST_SUBJ"));
    c.gimbal.command_period_us = 1000000u / static_cast<uint32_t>(get(r, "CAN_GMB_RATE_HZ"));
    c.gimbal.timeout_us = static_cast<uint64_t>(get(r, "CAN_GMB_TMO_MS")) * 1000u;
    return c;
}

}  // namespace can_network
