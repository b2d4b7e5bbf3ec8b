#include "boards/common/network/can_network_params.hpp"

namespace boards {

using P = CanNetworkParams;

const core::ParamField<CanNetworkParams> kCanNetworkParams[19] = {
    core::param(&P::node_id, "CAN_NODE_ID", 1, 0, 127, "", "Cyphal node-ID of this flight controller"),
    core::param(&P::sonar_tmo_ms, "CAN_SONAR_TMO_MS", 200, 10, 5000, "ms", "sonar range older than this is invalid"),
    core::param(&P::sonar_min_m, "CAN_SONAR_MIN_M", 0.02f, 0.f, 10.f, "m", "sonar usable range, lower end"),
    core::param(&P::sonar_max_m, "CAN_SONAR_MAX_M", 5.0f, 0.1f, 50.f, "m", "sonar usable range, upper end"),
    core::param(&P::gimbal_node, "CAN_GMBL_NODE", 21, 0, 127, "", "node-ID of the CAN gimbal"),
    core::param(&P::gimbal_cmd_subj, "CAN_GMB_CMD_SUBJ", 1200, 0, 6143, "", "subject-ID of the gimbal angular command"),
    core::param(&P::gimbal_st_subj, "CAN_GMB_ST_SUBJ", 1201, 0, 6143, "", "subject-ID of the gimbal status"),
    core::param(&P::gimbal_rate_hz, "CAN_GMB_RATE_HZ", 50, 1, 200, "Hz", "gimbal command publication rate"),
    core::param(&P::gimbal_tmo_ms, "CAN_GMB_TMO_MS", 500, 10, 5000, "ms", "gimbal reported lost after this silence"),
    core::param(&P::nav_node, "CAN_NAV_NODE", 22, 0, 127, "", "node-ID of the navigation node (IMU, position fix)"),
    core::param(&P::gyro_subj, "CAN_GYRO_SUBJ", 1300, 0, 6143, "", "subject-ID of angular_velocity.Vector3"),
    core::param(&P::accel_subj, "CAN_ACCEL_SUBJ", 1301, 0, 6143, "", "subject-ID of acceleration.Vector3"),
    core::param(&P::fix_subj, "CAN_FIX_SUBJ", 1302, 0, 6143, "", "subject-ID of dronecourse.nav.LocalFix"),
    core::param(&P::mag_subj, "CAN_MAG_SUBJ", 1303, 0, 6143, "", "subject-ID of magnetic_field_strength.Vector3"),
    core::param(&P::esc_sp_subj, "CAN_ESC_SP_SUBJ", 1400, 0, 6143, "", "subject-ID of the ESC setpoints (sp.Vector4)"),
    core::param(&P::esc_rdy_subj, "CAN_ESC_RDY_SUBJ", 1401, 0, 6143, "", "subject-ID of the ESC readiness"),
    core::param(&P::cam_node, "CAN_CAM_NODE", 23, 0, 127, "", "node-ID of the camera (target detections)"),
    core::param(&P::cam_subj, "CAN_CAM_SUBJ", 1310, 0, 6143, "", "subject-ID of dronecourse.vision.Detection"),
    core::param(&P::tgt_est_subj, "CAN_TGT_EST_SUBJ", 1600, 0, 6143, "", "subject-ID of the target-estimate telemetry"),
};

bool CanNetworkSettings::add(core::ParamRegistry& registry) {
    if (!binding_.add(registry, kCanNetworkParams, p_)) return false;
    if (!registry.add(kCanSensorIdParams, kCanSensorIdParamCount)) return false;
    for (size_t k = 0; k < kCanSensorIdParamCount; ++k) sensor_ids_[k] = registry.find(kCanSensorIdParams[k].name);
    registry_ = &registry;
    return true;
}

can_network::CanNetworkConfig CanNetworkSettings::config() const {
    const auto id8 = [this](core::IntParam p) { return static_cast<uint8_t>(binding_.get(p)); };
    const auto id16 = [this](core::IntParam p) { return static_cast<uint16_t>(binding_.get(p)); };
    const auto ms_to_us = [this](core::IntParam p) { return static_cast<uint64_t>(binding_.get(p)) * 1000u; };
    can_network::CanNetworkConfig c;
    c.node.node_id = id8(p_.node_id);
    // The registered sensors' IDs, two slots each in the registration's order.
    const core::ParamHandle* id = sensor_ids_;
#define BOARDS_CAN_SENSOR_IDS(name, Sample, topic)                           \
    c.name.source_node_id = static_cast<uint8_t>(registry_->get_int(*id++)); \
    c.name.subject_id = static_cast<uint16_t>(registry_->get_int(*id++));
    HAL_CAN_SENSORS(BOARDS_CAN_SENSOR_IDS)
#undef BOARDS_CAN_SENSOR_IDS
    c.sonar.timeout_us = ms_to_us(p_.sonar_tmo_ms);
    c.sonar.min_range_m = binding_.get(p_.sonar_min_m);
    c.sonar.max_range_m = binding_.get(p_.sonar_max_m);
    c.gimbal.source_node_id = id8(p_.gimbal_node);
    c.gimbal.command_subject_id = id16(p_.gimbal_cmd_subj);
    c.gimbal.status_subject_id = id16(p_.gimbal_st_subj);
    c.gimbal.command_period_us = 1000000u / static_cast<uint32_t>(binding_.get(p_.gimbal_rate_hz));
    c.gimbal.timeout_us = ms_to_us(p_.gimbal_tmo_ms);
    c.nav.source_node_id = id8(p_.nav_node);
    c.nav.gyro_subject_id = id16(p_.gyro_subj);
    c.nav.accel_subject_id = id16(p_.accel_subj);
    c.nav.fix_subject_id = id16(p_.fix_subj);
    // The magnetometer is a sensor of the navigation node: it speaks with that node's ID.
    c.mag.source_node_id = c.nav.source_node_id;
    c.mag.subject_id = id16(p_.mag_subj);
    c.esc.setpoint_subject_id = id16(p_.esc_sp_subj);
    c.esc.readiness_subject_id = id16(p_.esc_rdy_subj);
    c.camera.source_node_id = id8(p_.cam_node);
    c.camera.subject_id = id16(p_.cam_subj);
    c.telemetry.target_subject_id = id16(p_.tgt_est_subj);
    return c;
}

}  // namespace boards
