#pragma once
#include "drivers/can_network/can_network_config.hpp"
#include "sim_host/can/sim_gimbal_node.hpp"

namespace simcan {

// The simulated gimbal speaks on the IDs the flight controller is configured to hear: one place
// derives them from its CAN network configuration, for the SITL and the HIL alike (the registered
// sensors' nodes: sim_peripheral.hpp).
inline simcan::SimGimbalNodeConfig gimbal_node_config(const can_network::CanNetworkConfig& can) {
    simcan::SimGimbalNodeConfig c;
    c.node_id = can.gimbal.source_node_id;
    c.command_subject_id = can.gimbal.command_subject_id;
    c.status_subject_id = can.gimbal.status_subject_id;
    return c;
}

}  // namespace simcan
