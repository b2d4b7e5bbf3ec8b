#include "drivers/sonar/cyphal_sonar.hpp"

#include <cmath>

#include "drivers/cyphal/length_scalar.hpp"

namespace sonar {

CyphalSonar::CyphalSonar(cyphal::Node& node, const CyphalSonarConfig& config) : config_(config) {
    subscribed_ = node.subscribe(config.subject_id, cyphal::LengthScalar::kSize, "uavcan.si.sample.length.Scalar.1.0",
                                 &CyphalSonar::on_transfer, this);
}

void CyphalSonar::on_transfer(void* context, const cyphal::Transfer& transfer) {
    auto* self = static_cast<CyphalSonar*>(context);
    if (self->config_.source_node_id != CyphalSonarConfig::kAnySource &&
        transfer.source_node_id != self->config_.source_node_id) {
        ++self->ignored_sources_;
        return;
    }
    const cyphal::LengthScalar msg = cyphal::deserialize_length_scalar(transfer.payload, transfer.size);
    self->distance_m_ = msg.meter;
    // The receive time, not the sample's own timestamp: the network time is not synchronised
    // with the mission clock, and staleness is about when the data reached us.
    self->received_us_ = transfer.timestamp_us;
    self->have_reading_ = true;
    ++self->readings_;
}

bool CyphalSonar::read(hal::RangeSample& out) {
    out.timestamp_us = received_us_;
    out.distance_m = distance_m_;
    out.min_range_m = config_.min_range_m;
    out.max_range_m = config_.max_range_m;
    const bool fresh = have_reading_ && now_us_ <= received_us_ + config_.timeout_us;
    out.valid = fresh && std::isfinite(distance_m_) && distance_m_ >= config_.min_range_m &&
                distance_m_ <= config_.max_range_m;
    const bool newer = readings_ != readings_at_last_read_;
    readings_at_last_read_ = readings_;
    return newer;
}

}  // namespace sonar
