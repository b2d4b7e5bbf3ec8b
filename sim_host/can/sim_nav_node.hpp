#pragma once
#include <cstdint>

#include "drivers/cyphal/node.hpp"
#include "drivers/mag/cyphal_mag.hpp"
#include "drivers/nav/cyphal_nav.hpp"
#include "hal/imu.hpp"
#include "hal/magnetometer.hpp"
#include "hal/position_fix.hpp"

namespace simcan {

// The simulator as the vehicle's navigation node: each IMU sample goes out as an
// angular_velocity.Vector3 and an acceleration.Vector3 transfer with the same sample timestamp,
// each position fix as a dronecourse.nav.LocalFix, each magnetometer sample as a
// magnetic_field_strength.Vector3, plus the node's heartbeat. Every message carries its
// sample's measurement time, whenever it is sent.
class SimNavNode {
public:
    SimNavNode(hal::CanBus& bus, const nav::CyphalNavConfig& subjects, const mag::CyphalMagConfig& mag_config);

    void publish_imu(const hal::ImuSample& sample, uint64_t now_us);
    void publish_fix(const hal::PositionFixSample& sample, uint64_t now_us);
    void publish_mag(const hal::MagSample& sample, uint64_t now_us);
    void service(uint64_t now_us) { node_.service(now_us); }

    uint32_t imu_published() const { return imu_published_; }
    cyphal::Node& node() { return node_; }

private:
    cyphal::Node node_;
    int gyro_pub_ = -1;
    int accel_pub_ = -1;
    int fix_pub_ = -1;
    int mag_pub_ = -1;
    uint32_t imu_published_ = 0;
};

}  // namespace simcan
