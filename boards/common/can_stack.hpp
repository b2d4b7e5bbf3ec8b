#pragma once
#include <optional>

#include "drivers/camera/cyphal_camera.hpp"
#include "drivers/can_network/can_network_config.hpp"
#include "drivers/can_sensors/can_sensor_drivers.hpp"
#include "drivers/cyphal/io_service_group.hpp"
#include "drivers/cyphal/node.hpp"
#include "drivers/esc/cyphal_motors.hpp"
#include "drivers/gimbal/cyphal_gimbal.hpp"
#include "drivers/mag/cyphal_mag.hpp"
#include "drivers/nav/cyphal_nav.hpp"
#include "drivers/telemetry/cyphal_telemetry.hpp"
#include "hal/board.hpp"
#include "hal/can_bus.hpp"

namespace boards {

// The flight controller's CAN side on a board: the Cyphal node on the board's CanBus, and on the
// node the registered CAN sensors' drivers (hal/can_sensors.hpp: battery, sonar, barometer, ...),
// the gimbal, navigation (IMU + position fix), magnetometer, camera and ESC drivers and the
// telemetry downlink: everything the board senses, drives or reports crosses the bus, as
// on a vehicle built from CAN peripherals (and in HIL). The drivers need their node- and
// subject-IDs, so they are built once the parameters are loaded, in place (std::optional: static
// storage, no heap), and handed to the application as its hal::Devices.
class CanStack {
public:
    // User-provided on purpose: a constant-initialised CanStack would be placed in .data, its
    // ~10 KiB image copied from flash; built at start-up it lives in .bss.
    CanStack() {}

    // Once, after the parameters are loaded (a change takes effect at the next start).
    const hal::Devices& build(hal::CanBus& bus, const can_network::CanNetworkConfig& config);
    cyphal::Node* node() { return node_ ? &*node_ : nullptr; }
    hal::IoService& io() { return io_; }

private:
    // Node first: received transfers reach the drivers before they judge staleness; then every
    // registered sensor's driver, the gimbal and the ESCs.
    cyphal::IoServiceGroup<3 + hal::kCanSensorCount> io_;
    std::optional<cyphal::Node> node_;
#define CAN_STACK_SENSOR_DRIVER(name, Sample, topic) std::optional<can_sensors::DriverOf<hal::Sample>> name##_;
    HAL_CAN_SENSORS(CAN_STACK_SENSOR_DRIVER)
#undef CAN_STACK_SENSOR_DRIVER
    std::optional<gimbal::CyphalGimbal> gimbal_;
    std::optional<nav::CyphalNav> nav_;
    std::optional<mag::CyphalMag> mag_;
    std::optional<esc::CyphalMotors> esc_;
    std::optional<camera::CyphalCamera> camera_;
    std::optional<telemetry::CyphalTelemetry> telemetry_;
    std::optional<hal::Devices> devices_;
};

}  // namespace boards
