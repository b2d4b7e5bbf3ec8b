#pragma once
#include <cstdint>

#include "drivers/cyphal/node.hpp"
#include "drivers/cyphal_types/target_estimate.hpp"
#include "drivers/telemetry/cyphal_telemetry.hpp"

namespace simcan {

// A listener on the vehicle bus, as a ground station or logger plugged into it would be: keeps
// the flight controller's latest telemetry (its target estimate), for the referee in HIL,
// where the firmware's topics are inside the board.
class GroundStationNode {
public:
    GroundStationNode(hal::CanBus& bus, uint8_t node_id, uint8_t flight_controller_id,
                      const telemetry::CyphalTelemetryConfig& subjects);

    void service(uint64_t now_us) { node_.service(now_us); }
    // False until the first estimate has arrived.
    bool latest_target(cyphal::TargetEstimate& out) const;
    uint32_t target_estimates() const { return estimates_; }

private:
    static void on_target(void* context, const cyphal::Transfer& t);

    cyphal::Node node_;
    uint8_t flight_controller_id_;
    cyphal::TargetEstimate target_;
    uint32_t estimates_ = 0;
};

}  // namespace simcan
