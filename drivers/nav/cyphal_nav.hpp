#pragma once
#include <cstdint>

#include "drivers/cyphal/node.hpp"
#include "drivers/cyphal_types/local_fix.hpp"
#include "drivers/cyphal_types/vector3_sample.hpp"
#include "hal/imu.hpp"
#include "hal/position_fix.hpp"

namespace nav {

struct CyphalNavConfig {
    uint8_t source_node_id = 22;       // CAN_NAV_NODE
    uint16_t gyro_subject_id = 1300;   // CAN_GYRO_SUBJ: uavcan.si.sample.angular_velocity.Vector3.1.0
    uint16_t accel_subject_id = 1301;  // CAN_ACCEL_SUBJ: uavcan.si.sample.acceleration.Vector3.1.0
    uint16_t fix_subject_id = 1302;    // CAN_FIX_SUBJ: dronecourse.nav.LocalFix.1.0
    static constexpr uint8_t kAnySource = 0xFF;
};

// hal::Imu and hal::PositionFix over Cyphal, for a vehicle whose inertial and navigation sensors
// are CAN nodes (and for the HIL set-up, where the simulator is that node). An IMU sample is
// complete when a gyro and an accelerometer transfer carrying the same sample timestamp have
// both arrived; a lone half never reaches the firmware. The IMU sample is stamped with its
// arrival (it is a few hundred microseconds old); the position fix with its measurement time,
// which can be a tenth of a second earlier.
class CyphalNav : public hal::Imu, public hal::PositionFix {
public:
    CyphalNav(cyphal::Node& node, const CyphalNavConfig& config);
    bool subscribed() const { return subscribed_; }

    bool read(hal::ImuSample& out) override;
    bool read(hal::PositionFixSample& out) override;

    uint32_t imu_samples() const { return imu_samples_; }
    uint32_t unpaired_halves() const { return unpaired_; }  // a gyro or accel sample whose twin never came
    uint32_t ignored_sources() const { return ignored_sources_; }

private:
    static void on_gyro(void* context, const cyphal::Transfer& t);
    static void on_accel(void* context, const cyphal::Transfer& t);
    static void on_fix(void* context, const cyphal::Transfer& t);
    bool accept(const cyphal::Transfer& t);
    void try_pair(uint64_t received_us);

    CyphalNavConfig config_;
    bool subscribed_ = false;
    cyphal::Vector3Sample gyro_, accel_;
    bool have_gyro_ = false, have_accel_ = false;
    hal::ImuSample imu_;
    bool imu_fresh_ = false;
    uint32_t imu_samples_ = 0;
    uint32_t unpaired_ = 0;
    hal::PositionFixSample fix_;
    bool fix_fresh_ = false;
    uint32_t ignored_sources_ = 0;
};

}  // namespace nav
