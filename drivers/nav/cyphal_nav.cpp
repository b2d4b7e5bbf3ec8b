#include "drivers/nav/cyphal_nav.hpp"

#include "drivers/cyphal_types/sample_time.hpp"

namespace nav {

CyphalNav::CyphalNav(cyphal::Node& node, const CyphalNavConfig& config) : config_(config) {
    subscribed_ = node.subscribe(config.gyro_subject_id, cyphal::Vector3Sample::kSize,
                                 "uavcan.si.sample.angular_velocity.Vector3.1.0", &CyphalNav::on_gyro, this) &&
                  node.subscribe(config.accel_subject_id, cyphal::Vector3Sample::kSize,
                                 "uavcan.si.sample.acceleration.Vector3.1.0", &CyphalNav::on_accel, this) &&
                  node.subscribe(config.fix_subject_id, cyphal::kLocalFixSize, "dronecourse.nav.LocalFix.1.0",
                                 &CyphalNav::on_fix, this);
}

bool CyphalNav::accept(const cyphal::Transfer& t) {
    if (config_.source_node_id != CyphalNavConfig::kAnySource && t.source_node_id != config_.source_node_id) {
        ++ignored_sources_;
        return false;
    }
    return true;
}

void CyphalNav::on_gyro(void* context, const cyphal::Transfer& t) {
    auto* self = static_cast<CyphalNav*>(context);
    if (!self->accept(t)) return;
    if (self->have_gyro_) ++self->unpaired_;  // the previous gyro half never found its accel
    self->gyro_ = cyphal::deserialize_vector3_sample(t.payload, t.size);
    self->have_gyro_ = true;
    self->try_pair(t.timestamp_us);
}

void CyphalNav::on_accel(void* context, const cyphal::Transfer& t) {
    auto* self = static_cast<CyphalNav*>(context);
    if (!self->accept(t)) return;
    if (self->have_accel_) ++self->unpaired_;
    self->accel_ = cyphal::deserialize_vector3_sample(t.payload, t.size);
    self->have_accel_ = true;
    self->try_pair(t.timestamp_us);
}

void CyphalNav::try_pair(uint64_t received_us) {
    if (!have_gyro_ || !have_accel_) return;
    if (gyro_.timestamp_us != accel_.timestamp_us) {
        // Keep the newer half: it may still meet its twin; the older one is lost.
        ++unpaired_;
        if (gyro_.timestamp_us < accel_.timestamp_us) {
            have_gyro_ = false;
        } else {
            have_accel_ = false;
        }
        return;
    }
    imu_.timestamp_us = received_us;
    for (int i = 0; i < 3; ++i) {
        imu_.gyro_rad_s[i] = gyro_.value[i];
        imu_.accel_m_s2[i] = accel_.value[i];
    }
    have_gyro_ = have_accel_ = false;
    imu_fresh_ = true;
    ++imu_samples_;
}

void CyphalNav::on_fix(void* context, const cyphal::Transfer& t) {
    auto* self = static_cast<CyphalNav*>(context);
    if (!self->accept(t)) return;
    hal::PositionFixSample& s = self->fix_;
    s = cyphal::deserialize_local_fix(t.payload, t.size);
    // When the fix was measured, not when it arrived: a receiver's solution is tens of
    // milliseconds old by the time it is on the bus, and a filter must fuse it at its own time.
    s.timestamp_us = cyphal::measurement_time_us(s.timestamp_us, t.timestamp_us);
    self->fix_fresh_ = true;
}

bool CyphalNav::read(hal::ImuSample& out) {
    out = imu_;
    bool fresh = imu_fresh_;
    imu_fresh_ = false;
    return fresh;
}

bool CyphalNav::read(hal::PositionFixSample& out) {
    out = fix_;
    bool fresh = fix_fresh_;
    fix_fresh_ = false;
    return fresh;
}

}  // namespace nav
