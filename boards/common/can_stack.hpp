#pragma once
#include "boards/common/device_slots.hpp"
#include "boards/common/late.hpp"
#include "drivers/camera/cyphal_camera.hpp"
#include "drivers/can_network/can_network_config.hpp"
#include "drivers/cyphal/io_service_group.hpp"
#include "drivers/cyphal/node.hpp"
#include "drivers/esc/cyphal_motors.hpp"
#include "drivers/gimbal/cyphal_gimbal.hpp"
#include "drivers/mag/cyphal_mag.hpp"
#include "drivers/nav/cyphal_nav.hpp"
#include "drivers/sonar/cyphal_sonar.hpp"
#include "drivers/telemetry/cyphal_telemetry.hpp"
#include "hal/board.hpp"
#include "hal/can_bus.hpp"

namespace boards {

// The flight controller's CAN side on a board: the Cyphal node on the board's CanBus, and on the
// node the sonar, gimbal, navigation (IMU + position fix), magnetometer, camera and ESC drivers and the
// telemetry downlink: everything the board senses, drives or reports crosses the bus, as on a vehicle built from CAN peripherals (and in
// HIL). The Board refers to the slots and to io() from the start; build() creates the drivers
// from the parameters once they are loaded and attaches them.
class CanStack {
public:
    RangeFinderSlot& range_finder() { return range_finder_; }
    GimbalSlot& gimbal() { return gimbal_; }
    ImuSlot& imu() { return imu_; }
    PositionFixSlot& position_fix() { return position_fix_; }
    MagnetometerSlot& magnetometer() { return magnetometer_; }
    MotorsSlot& motors() { return motors_; }
    CameraSlot& camera() { return camera_; }
    TelemetrySlot& telemetry() { return telemetry_; }
    CanStatusSlot& status() { return status_; }
    hal::IoService& io() { return io_; }

    // Once, after the parameters are loaded (a change takes effect at the next start).
    void build(hal::CanBus& bus, const can_network::CanNetworkConfig& config);
    bool built() const { return static_cast<bool>(node_); }
    cyphal::Node* node() const { return node_.get(); }

private:
    RangeFinderSlot range_finder_;
    GimbalSlot gimbal_;
    ImuSlot imu_;
    PositionFixSlot position_fix_;
    MagnetometerSlot magnetometer_;
    MotorsSlot motors_;
    CameraSlot camera_;
    TelemetrySlot telemetry_;
    CanStatusSlot status_;
    // Node first: received transfers reach the drivers before they judge staleness.
    cyphal::IoServiceGroup<4> io_;
    Late<cyphal::Node> node_;
    Late<sonar::CyphalSonar> sonar_;
    Late<gimbal::CyphalGimbal> gimbal_driver_;
    Late<nav::CyphalNav> nav_;
    Late<mag::CyphalMag> mag_;
    Late<esc::CyphalMotors> esc_;
    Late<camera::CyphalCamera> camera_driver_;
    Late<telemetry::CyphalTelemetry> telemetry_driver_;
};

}  // namespace boards
