#pragma once
#include <cstdint>

#include "drivers/cyphal/node.hpp"
#include "hal/telemetry.hpp"

namespace telemetry {

struct CyphalTelemetryConfig {
    uint16_t target_subject_id = 1600;  // CAN_TGT_EST_SUBJ: dronecourse.tracking.TargetEstimate.1.0
};

// hal::Telemetry as Cyphal messages from the flight controller's own node. A send the node
// cannot queue is counted, not retried: the next estimate supersedes it.
class CyphalTelemetry : public hal::Telemetry {
public:
    CyphalTelemetry(cyphal::Node& node, const CyphalTelemetryConfig& config);
    bool advertised() const { return target_pub_ >= 0; }

    void send_target(const hal::TargetTelemetry& estimate, uint64_t now_us) override;

    uint32_t sent() const { return sent_; }
    uint32_t dropped() const { return dropped_; }

private:
    cyphal::Node& node_;
    int target_pub_ = -1;
    uint32_t sent_ = 0;
    uint32_t dropped_ = 0;
};

}  // namespace telemetry
