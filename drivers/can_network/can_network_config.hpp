#pragma once

#include "drivers/camera/cyphal_camera.hpp"
#include "drivers/can_sensors/can_sensor_drivers.hpp"
#include "drivers/cyphal/node.hpp"
#include "drivers/esc/cyphal_motors.hpp"
#include "drivers/nav/cyphal_nav.hpp"
#include "drivers/gimbal/cyphal_gimbal.hpp"
#include "drivers/mag/cyphal_mag.hpp"
#include "drivers/telemetry/cyphal_telemetry.hpp"

namespace can_network {

// The flight controller's side of the CAN network: every driver's configuration in one place.
// The parameters that describe it are where the object graph is built
// (boards/common/network/can_network_params.hpp).
struct CanNetworkConfig {
    cyphal::NodeConfig node;
    // The registered CAN sensors (hal/can_sensors.hpp), each by its name: sonar, battery, ...
#define CAN_NETWORK_SENSOR_CONFIG(name, Sample, topic) can_sensors::ConfigOf<hal::Sample> name;
    HAL_CAN_SENSORS(CAN_NETWORK_SENSOR_CONFIG)
#undef CAN_NETWORK_SENSOR_CONFIG
    gimbal::CyphalGimbalConfig gimbal;
    nav::CyphalNavConfig nav;  // IMU and position fix, when they sit on the bus (HIL)
    mag::CyphalMagConfig mag;  // the magnetometer, on the navigation node
    esc::CyphalMotorsConfig esc;
    camera::CyphalCameraConfig camera;           // target detections from a camera node (HIL)
    telemetry::CyphalTelemetryConfig telemetry;  // what the flight controller reports
};

}  // namespace can_network
