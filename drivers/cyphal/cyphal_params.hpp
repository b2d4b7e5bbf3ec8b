#pragma once
#include <cstddef>

#include "firmware/core/params.hpp"

// Parameters of the CAN network: node-IDs and subject-IDs (read by main() at start; a change
// takes effect at the next start) and the drivers' rates and timeouts. Defaults:
//   CAN_NODE_ID      1     this flight controller's node-ID
//   CAN_SONAR_NODE   20    node-ID of the sonar (the SITL gives it to its simulated node)
//   CAN_SONAR_SUBJ   1100  uavcan.si.sample.length.Scalar.1.0 range subject
//   CAN_SONAR_TMO_MS 200   range older than this is reported invalid
//   CAN_SONAR_MIN_M  0.02  usable range, lower end
//   CAN_SONAR_MAX_M  5.0   usable range, upper end
//   CAN_GMBL_NODE    21    node-ID of the gimbal
//   CAN_GMB_CMD_SUBJ 1200  dronecourse.gimbal.AngularCommand.1.0 subject
//   CAN_GMB_ST_SUBJ  1201  dronecourse.gimbal.Status.1.0 subject
//   CAN_GMB_RATE_HZ  50    command publication rate
//   CAN_GMB_TMO_MS   500   gimbal reported lost after this much silence
extern const core::ParamDef kCyphalParams[];
extern const size_t kCyphalParamCount;
