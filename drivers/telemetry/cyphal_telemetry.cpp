#include "drivers/telemetry/cyphal_telemetry.hpp"

#include "drivers/cyphal_types/target_estimate.hpp"

namespace telemetry {

CyphalTelemetry::CyphalTelemetry(cyphal::Node& node, const CyphalTelemetryConfig& config) : node_(node) {
    target_pub_ = node.advertise(config.target_subject_id, "dronecourse.tracking.TargetEstimate.1.0");
}

void CyphalTelemetry::send_target(const hal::TargetTelemetry& e, uint64_t now_us) {
    cyphal::TargetEstimate m;
    m.timestamp_us = e.timestamp_us;
    for (int i = 0; i < 3; ++i) {
        m.position_m[i] = e.position_m[i];
        m.velocity_m_s[i] = e.velocity_m_s[i];
        m.var_position_m2[i] = e.var_position_m2[i];
    }
    m.valid = e.valid;
    uint8_t buf[cyphal::TargetEstimate::kSize];
    const size_t n = cyphal::serialize(m, buf, sizeof buf);
    if (target_pub_ >= 0 && node_.publish(target_pub_, buf, n, now_us)) {
        ++sent_;
    } else {
        ++dropped_;
    }
}

}  // namespace telemetry
