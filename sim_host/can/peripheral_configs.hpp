#pragma once
#include <algorithm>

#include "drivers/can_network/can_network_config.hpp"
#include "sim_host/can/sim_gimbal_node.hpp"
#include "sim_host/can/sim_sonar_node.hpp"

namespace simcan {

// The simulated sonar and gimbal speak on the IDs the flight controller is configured to hear:
// one place derives them from its CAN network configuration, for the SITL and the HIL alike.
inline simcan::SimSonarNodeConfig sonar_node_config(const can_network::CanNetworkConfig& can, double rate_hz) {
    simcan::SimSonarNodeConfig c;
    c.node_id = can.sonar.source_node_id;
    c.subject_id = can.sonar.subject_id;
    c.period_us = static_cast<uint64_t>(1e6 / std::max(1.0, rate_hz));
    return c;
}

inline simcan::SimGimbalNodeConfig gimbal_node_config(const can_network::CanNetworkConfig& can) {
    simcan::SimGimbalNodeConfig c;
    c.node_id = can.gimbal.source_node_id;
    c.command_subject_id = can.gimbal.command_subject_id;
    c.status_subject_id = can.gimbal.status_subject_id;
    return c;
}

}  // namespace simcan
