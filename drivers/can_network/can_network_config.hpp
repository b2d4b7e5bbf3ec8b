#pragma once

#include "drivers/battery/cyphal_battery.hpp"
#include "drivers/camera/cyphal_camera.hpp"
#include "drivers/cyphal/node.hpp"
#include "drivers/esc/cyphal_motors.hpp"
#include "drivers/nav/cyphal_nav.hpp"
#include "drivers/gimbal/cyphal_gimbal.hpp"
#include "drivers/mag/cyphal_mag.hpp"
#include "drivers/sonar/cyphal_sonar.hpp"
#include "drivers/telemetry/cyphal_telemetry.hpp"

namespace can_network {

// The flight controller's side of the CAN network: every driver's configuration in one place.
// The parameters that describe it are where the object graph is built
// (boards/common/network/can_network_params.hpp).
struct CanNetworkConfig {
    cyphal::NodeConfig node;
    sonar::CyphalSonarConfig sonar;
    gimbal::CyphalGimbalConfig gimbal;
    nav::CyphalNavConfig nav;              // IMU and position fix, when they sit on the bus (HIL)
    mag::CyphalMagConfig mag;              // the magnetometer, on the navigation node
    battery::CyphalBatteryConfig battery;  // the battery monitor (UDRAL energy source)
    esc::CyphalMotorsConfig esc;
    camera::CyphalCameraConfig camera;           // target detections from a camera node (HIL)
    telemetry::CyphalTelemetryConfig telemetry;  // what the flight controller reports
};

}  // namespace can_network
