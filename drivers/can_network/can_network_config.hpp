#pragma once

#include "drivers/camera/cyphal_camera.hpp"
#include "drivers/cyphal/node.hpp"
#include "drivers/esc/cyphal_motors.hpp"
#include "drivers/nav/cyphal_nav.hpp"
#include "drivers/gimbal/cyphal_gimbal.hpp"
#include "drivers/mag/cyphal_mag.hpp"
#include "drivers/sonar/cyphal_sonar.hpp"
#include "drivers/telemetry/cyphal_telemetry.hpp"
#include "firmware/core/params.hpp"

namespace can_network {

// The flight controller's side of the CAN network, as its parameters describe it. Every main()
// (a board's, the SITL's) reads this once at start, before building the drivers, which is why a
// change of these parameters takes effect at the next start.
struct CanNetworkConfig {
    cyphal::NodeConfig node;
    sonar::CyphalSonarConfig sonar;
    gimbal::CyphalGimbalConfig gimbal;
    nav::CyphalNavConfig nav;    // IMU and position fix, when they sit on the bus (HIL)
    mag::CyphalMagConfig mag;    // the magnetometer, on the navigation node
    esc::CyphalMotorsConfig esc;
    camera::CyphalCameraConfig camera;  // target detections from a camera node (HIL)
    telemetry::CyphalTelemetryConfig telemetry;  // what the flight controller reports
};

// Subject- and node-IDs of the navigation node, the ESCs and the camera (a vehicle whose IMU,
// position fix, ESCs and camera are CAN nodes, as in the HIL set-up):
//   CAN_NAV_NODE 22, CAN_GYRO_SUBJ 1300, CAN_ACCEL_SUBJ 1301, CAN_FIX_SUBJ 1302, CAN_MAG_SUBJ 1303,
//   CAN_ESC_SP_SUBJ 1400, CAN_ESC_RDY_SUBJ 1401, CAN_CAM_NODE 23, CAN_CAM_SUBJ 1310,
// and the flight controller's own telemetry: CAN_TGT_EST_SUBJ 1600.
extern const core::ParamDef kVehicleBusParams[];
extern const size_t kVehicleBusParamCount;

// registry must hold kCyphalParams (drivers/cyphal/cyphal_params.hpp); kVehicleBusParams are
// read when present, else the drivers' defaults stand.
CanNetworkConfig read_can_network_config(const core::ParamRegistry& registry);

}  // namespace can_network
