#include "drivers/mag/cyphal_mag.hpp"

#include "drivers/cyphal_types/sample_time.hpp"

namespace mag {
namespace {
// Converted in double so that gauss -> tesla -> gauss comes back to the same float.
constexpr double kTeslaPerGauss = 1e-4;
}  // namespace

cyphal::Vector3Sample to_message(const hal::MagSample& s) {
    cyphal::Vector3Sample m;
    m.timestamp_us = s.timestamp_us;
    for (int i = 0; i < 3; ++i) m.value[i] = static_cast<float>(s.field_gauss[i] * kTeslaPerGauss);
    return m;
}

hal::MagSample from_message(const cyphal::Vector3Sample& m) {
    hal::MagSample s;
    s.timestamp_us = m.timestamp_us;
    for (int i = 0; i < 3; ++i) s.field_gauss[i] = static_cast<float>(m.value[i] / kTeslaPerGauss);
    return s;
}

CyphalMag::CyphalMag(cyphal::Node& node, const CyphalMagConfig& config) : config_(config) {
    subscribed_ = node.subscribe(config.subject_id, cyphal::Vector3Sample::kSize,
                                 "uavcan.si.sample.magnetic_field_strength.Vector3.1.0", &CyphalMag::on_transfer, this);
}

void CyphalMag::on_transfer(void* context, const cyphal::Transfer& t) {
    auto* self = static_cast<CyphalMag*>(context);
    if (self->config_.source_node_id != CyphalMagConfig::kAnySource && t.source_node_id != self->config_.source_node_id) {
        ++self->ignored_sources_;
        return;
    }
    if (t.size < cyphal::Vector3Sample::kSize) {
        ++self->truncated_;
        return;
    }
    if (self->fresh_) ++self->overwritten_;
    self->latest_ = from_message(cyphal::deserialize_vector3_sample(t.payload, t.size));
    self->latest_.timestamp_us = cyphal::measurement_time_us(self->latest_.timestamp_us, t.timestamp_us);
    self->fresh_ = true;
    ++self->samples_;
}

bool CyphalMag::read(hal::MagSample& out) {
    if (!fresh_) return false;
    out = latest_;
    fresh_ = false;
    return true;
}

}  // namespace mag
