#include "drivers/cyphal/cyphal_params.hpp"

using core::ParamDef;
using core::ParamType;

// Subject-IDs are from the unregulated range (0..6143); 7509 (heartbeat) is fixed by the standard.
const ParamDef kCyphalParams[] = {
    {"CAN_NODE_ID", ParamType::Int32, 1, 0, 127, "", "Cyphal node-ID of this flight controller"},
    {"CAN_SONAR_NODE", ParamType::Int32, 20, 0, 127, "", "node-ID of the CAN sonar"},
    {"CAN_SONAR_SUBJ", ParamType::Int32, 1100, 0, 6143, "", "subject-ID of the sonar range (length.Scalar)"},
    {"CAN_SONAR_TMO_MS", ParamType::Int32, 200, 10, 5000, "ms", "sonar range older than this is invalid"},
    {"CAN_SONAR_MIN_M", ParamType::Float, 0.02f, 0.f, 10.f, "m", "sonar usable range, lower end"},
    {"CAN_SONAR_MAX_M", ParamType::Float, 5.0f, 0.1f, 50.f, "m", "sonar usable range, upper end"},
    {"CAN_GMBL_NODE", ParamType::Int32, 21, 0, 127, "", "node-ID of the CAN gimbal"},
    {"CAN_GMB_CMD_SUBJ", ParamType::Int32, 1200, 0, 6143, "", "subject-ID of the gimbal angular command"},
    {"CAN_GMB_ST_SUBJ", ParamType::Int32, 1201, 0, 6143, "", "subject-ID of the gimbal status"},
    {"CAN_GMB_RATE_HZ", ParamType::Int32, 50, 1, 200, "Hz", "gimbal command publication rate"},
    {"CAN_GMB_TMO_MS", ParamType::Int32, 500, 10, 5000, "ms", "gimbal reported lost after this silence"},
};
const size_t kCyphalParamCount = sizeof kCyphalParams / sizeof kCyphalParams[0];
