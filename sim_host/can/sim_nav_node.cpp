#include "sim_host/can/sim_nav_node.hpp"

#include "drivers/cyphal_types/local_fix.hpp"
#include "drivers/cyphal_types/vector3_sample.hpp"

namespace simcan {

SimNavNode::SimNavNode(hal::CanBus& bus, const nav::CyphalNavConfig& subjects, const mag::CyphalMagConfig& mag_config)
    : node_(bus, cyphal::NodeConfig::with_id(subjects.source_node_id)) {
    // The IMU is what the control loop waits for: it goes out ahead of everything else.
    gyro_pub_ = node_.advertise(subjects.gyro_subject_id, "uavcan.si.sample.angular_velocity.Vector3.1.0",
                                cyphal::Priority::Fast);
    accel_pub_ = node_.advertise(subjects.accel_subject_id, "uavcan.si.sample.acceleration.Vector3.1.0",
                                 cyphal::Priority::Fast);
    fix_pub_ = node_.advertise(subjects.fix_subject_id, "dronecourse.nav.LocalFix.1.0");
    mag_pub_ = node_.advertise(mag_config.subject_id, "uavcan.si.sample.magnetic_field_strength.Vector3.1.0");
}

void SimNavNode::publish_imu(const hal::ImuSample& s, uint64_t now_us) {
    cyphal::Vector3Sample gyro, accel;
    gyro.timestamp_us = accel.timestamp_us = s.timestamp_us;
    for (int i = 0; i < 3; ++i) {
        gyro.value[i] = s.gyro_rad_s[i];
        accel.value[i] = s.accel_m_s2[i];
    }
    uint8_t buf[cyphal::Vector3Sample::kSize];
    bool ok = node_.publish(gyro_pub_, buf, cyphal::serialize(gyro, buf, sizeof buf), now_us);
    ok = node_.publish(accel_pub_, buf, cyphal::serialize(accel, buf, sizeof buf), now_us) && ok;
    if (ok) ++imu_published_;
}

void SimNavNode::publish_fix(const hal::PositionFixSample& s, uint64_t now_us) {
    uint8_t buf[cyphal::kLocalFixSize];
    node_.publish(fix_pub_, buf, cyphal::serialize(s, buf, sizeof buf), now_us);
}

void SimNavNode::publish_mag(const hal::MagSample& s, uint64_t now_us) {
    uint8_t buf[cyphal::Vector3Sample::kSize];
    node_.publish(mag_pub_, buf, cyphal::serialize(mag::to_message(s), buf, sizeof buf), now_us);
}

}  // namespace simcan
