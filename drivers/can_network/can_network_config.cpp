#include "drivers/can_network/can_network_config.hpp"

namespace can_network {
namespace {

int32_t get(const core::ParamRegistry& r, const char* name) { return r.get_int(r.find(name)); }

template <class T>
void get_if_present(const core::ParamRegistry& r, const char* name, T& field) {
    core::ParamHandle h = r.find(name);
    if (h.valid()) field = static_cast<T>(r.get_int(h));
}

}  // namespace

const core::ParamDef kVehicleBusParams[] = {
    {"CAN_NAV_NODE", core::ParamType::Int32, 22, 0, 127, "", "node-ID of the navigation node (IMU, position fix)"},
    {"CAN_GYRO_SUBJ", core::ParamType::Int32, 1300, 0, 6143, "", "subject-ID of angular_velocity.Vector3"},
    {"CAN_ACCEL_SUBJ", core::ParamType::Int32, 1301, 0, 6143, "", "subject-ID of acceleration.Vector3"},
    {"CAN_FIX_SUBJ", core::ParamType::Int32, 1302, 0, 6143, "", "subject-ID of dronecourse.nav.LocalFix"},
    {"CAN_MAG_SUBJ", core::ParamType::Int32, 1303, 0, 6143, "", "subject-ID of magnetic_field_strength.Vector3"},
    {"CAN_ESC_SP_SUBJ", core::ParamType::Int32, 1400, 0, 6143, "", "subject-ID of the ESC setpoints (sp.Vector4)"},
    {"CAN_ESC_RDY_SUBJ", core::ParamType::Int32, 1401, 0, 6143, "", "subject-ID of the ESC readiness"},
    {"CAN_CAM_NODE", core::ParamType::Int32, 23, 0, 127, "", "node-ID of the camera (target detections)"},
    {"CAN_CAM_SUBJ", core::ParamType::Int32, 1310, 0, 6143, "", "subject-ID of dronecourse.vision.Detection"},
    {"CAN_TGT_EST_SUBJ", core::ParamType::Int32, 1600, 0, 6143, "", "subject-ID of the target-estimate telemetry"},
};
const size_t kVehicleBusParamCount = sizeof(kVehicleBusParams) / sizeof(kVehicleBusParams[0]);

CanNetworkConfig read_can_network_config(const core::ParamRegistry& r) {
    CanNetworkConfig c;
    c.node.node_id = static_cast<uint8_t>(get(r, "CAN_NODE_ID"));
    c.sonar.source_node_id = static_cast<uint8_t>(get(r, "CAN_SONAR_NODE"));
    c.sonar.subject_id = static_cast<uint16_t>(get(r, "CAN_SONAR_SUBJ"));
    c.sonar.timeout_us = static_cast<uint64_t>(get(r, "CAN_SONAR_TMO_MS")) * 1000u;
    c.sonar.min_range_m = r.get_float(r.find("CAN_SONAR_MIN_M"));
    c.sonar.max_range_m = r.get_float(r.find("CAN_SONAR_MAX_M"));
    c.gimbal.source_node_id = static_cast<uint8_t>(get(r, "CAN_GMBL_NODE"));
    c.gimbal.command_subject_id = static_cast<uint16_t>(get(r, "CAN_GMB_CMD_SUBJ"));
    c.gimbal.status_subject_id = static_cast<uint16_t>(get(r, "CAN_GMB_ST_SUBJ"));
    c.gimbal.command_period_us = 1000000u / static_cast<uint32_t>(get(r, "CAN_GMB_RATE_HZ"));
    c.gimbal.timeout_us = static_cast<uint64_t>(get(r, "CAN_GMB_TMO_MS")) * 1000u;
    get_if_present(r, "CAN_NAV_NODE", c.nav.source_node_id);
    get_if_present(r, "CAN_GYRO_SUBJ", c.nav.gyro_subject_id);
    get_if_present(r, "CAN_ACCEL_SUBJ", c.nav.accel_subject_id);
    get_if_present(r, "CAN_FIX_SUBJ", c.nav.fix_subject_id);
    // The magnetometer is a sensor of the navigation node: it speaks with that node's ID.
    c.mag.source_node_id = c.nav.source_node_id;
    get_if_present(r, "CAN_MAG_SUBJ", c.mag.subject_id);
    get_if_present(r, "CAN_ESC_SP_SUBJ", c.esc.setpoint_subject_id);
    get_if_present(r, "CAN_ESC_RDY_SUBJ", c.esc.readiness_subject_id);
    get_if_present(r, "CAN_CAM_NODE", c.camera.source_node_id);
    get_if_present(r, "CAN_CAM_SUBJ", c.camera.subject_id);
    get_if_present(r, "CAN_TGT_EST_SUBJ", c.telemetry.target_subject_id);
    return c;
}

}  // namespace can_network
