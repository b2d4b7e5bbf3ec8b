#pragma once
#include <cstdint>

#include "drivers/battery/cyphal_battery.hpp"
#include "drivers/cyphal/node.hpp"
#include "hal/battery.hpp"
#include "hal/can_bus.hpp"

namespace simcan {

// The simulator as the vehicle's battery monitor, a Cyphal node of its own (a UDRAL battery):
// each monitor sample goes out as a reg.udral.physics.electricity.SourceTs.0.1 with its
// measurement time, plus the node's heartbeat.
class SimBatteryNode {
public:
    SimBatteryNode(hal::CanBus& bus, const battery::CyphalBatteryConfig& config);

    void publish(const hal::BatterySample& sample, uint64_t now_us);
    void service(uint64_t now_us) { node_.service(now_us); }

    uint32_t published() const { return published_; }
    cyphal::Node& node() { return node_; }

private:
    cyphal::Node node_;
    int publication_ = -1;
    uint32_t published_ = 0;
};

}  // namespace simcan
