#include "drivers/battery/cyphal_battery.hpp"

#include <cmath>

#include "drivers/cyphal_types/sample_time.hpp"

namespace battery {

bool plausible(const hal::BatterySample& s) {
    if (!std::isfinite(s.current_a) || !std::isfinite(s.voltage_v) || !std::isfinite(s.energy_j) ||
        !std::isfinite(s.full_energy_j))
        return false;
    // A pack being charged in flight would draw a negative current; its energy can be neither
    // negative nor past full (a little past, for the monitor's rounding).
    return s.voltage_v >= 0.f && s.energy_j >= 0.f && s.full_energy_j >= 0.f &&
           (s.full_energy_j == 0.f || s.energy_j <= 1.01f * s.full_energy_j);
}

CyphalBattery::CyphalBattery(cyphal::Node& node, const CyphalBatteryConfig& config) : config_(config) {
    subscribed_ = node.subscribe(config.subject_id, cyphal::kSourceTsSize, "reg.udral.physics.electricity.SourceTs.0.1",
                                 &CyphalBattery::on_transfer, this);
}

void CyphalBattery::on_transfer(void* context, const cyphal::Transfer& t) {
    auto* self = static_cast<CyphalBattery*>(context);
    if (self->config_.source_node_id != CyphalBatteryConfig::kAnySource && t.source_node_id != self->config_.source_node_id) {
        ++self->ignored_sources_;
        return;
    }
    if (t.size < cyphal::kSourceTsSize) {
        ++self->truncated_;
        return;
    }
    hal::BatterySample s = cyphal::deserialize_source_ts(t.payload, t.size);
    if (!plausible(s)) {
        ++self->implausible_;
        return;
    }
    if (self->fresh_) ++self->overwritten_;
    s.timestamp_us = cyphal::measurement_time_us(s.timestamp_us, t.timestamp_us);
    self->latest_ = s;
    self->fresh_ = true;
    ++self->samples_;
}

bool CyphalBattery::read(hal::BatterySample& out) {
    if (!fresh_) return false;
    out = latest_;
    fresh_ = false;
    return true;
}

}  // namespace battery
