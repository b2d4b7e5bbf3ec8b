#pragma once
#include <cstddef>

#include "drivers/can_network/can_network_config.hpp"
#include "firmware/core/param_set.hpp"

namespace boards {

// The CAN network's parameters, where the object graph is built (a board's main(), the SITL, the
// HIL executable): node- and subject-IDs, rates and timeouts. Read once at start, before the
// drivers are built, which is why a change takes effect at the next start. Subject-IDs are from
// the unregulated range (0..6143); 7509 (heartbeat) is fixed by the standard.
struct CanNetworkParams {
    core::IntParam node_id;          // CAN_NODE_ID
    core::IntParam sonar_tmo_ms;     // CAN_SONAR_TMO_MS
    core::FloatParam sonar_min_m;    // CAN_SONAR_MIN_M
    core::FloatParam sonar_max_m;    // CAN_SONAR_MAX_M
    core::IntParam gimbal_node;      // CAN_GMBL_NODE
    core::IntParam gimbal_cmd_subj;  // CAN_GMB_CMD_SUBJ
    core::IntParam gimbal_st_subj;   // CAN_GMB_ST_SUBJ
    core::IntParam gimbal_rate_hz;   // CAN_GMB_RATE_HZ
    core::IntParam gimbal_tmo_ms;    // CAN_GMB_TMO_MS
    core::IntParam nav_node;         // CAN_NAV_NODE
    core::IntParam gyro_subj;        // CAN_GYRO_SUBJ
    core::IntParam accel_subj;       // CAN_ACCEL_SUBJ
    core::IntParam fix_subj;         // CAN_FIX_SUBJ
    core::IntParam mag_subj;         // CAN_MAG_SUBJ
    core::IntParam esc_sp_subj;      // CAN_ESC_SP_SUBJ
    core::IntParam esc_rdy_subj;     // CAN_ESC_RDY_SUBJ
    core::IntParam cam_node;         // CAN_CAM_NODE
    core::IntParam cam_subj;         // CAN_CAM_SUBJ
    core::IntParam tgt_est_subj;     // CAN_TGT_EST_SUBJ
};

extern const core::ParamField<CanNetworkParams> kCanNetworkParams[19];

// Two rows a registered CAN sensor (hal/can_sensors.hpp), in its order: CAN_<X>_NODE and
// CAN_<X>_SUBJ with the defaults and bounds its driver gives (can_sensors::SensorDriver).
constexpr core::ParamDef id_param(const can_sensors::IdParam& p) {
    return {p.name, core::ParamType::Int32, static_cast<float>(p.default_value), 0.f, static_cast<float>(p.max_value), "",
            p.description};
}
#define BOARDS_CAN_SENSOR_ID_PARAMS(name, Sample, topic)     \
    id_param(can_sensors::SensorDriver<hal::Sample>::kNode), \
        id_param(can_sensors::SensorDriver<hal::Sample>::kSubject),
inline constexpr core::ParamDef kCanSensorIdParams[] = {HAL_CAN_SENSORS(BOARDS_CAN_SENSOR_ID_PARAMS)};
#undef BOARDS_CAN_SENSOR_ID_PARAMS
constexpr size_t kCanSensorIdParamCount = sizeof(kCanSensorIdParams) / sizeof(kCanSensorIdParams[0]);

// The table bound to a registry, and the drivers' configuration it describes.
class CanNetworkSettings {
public:
    bool add(core::ParamRegistry& registry);
    can_network::CanNetworkConfig config() const;

private:
    core::ParamBinding binding_;
    CanNetworkParams p_;
    const core::ParamRegistry* registry_ = nullptr;
    core::ParamHandle sensor_ids_[kCanSensorIdParamCount];  // kCanSensorIdParams' slots
};

}  // namespace boards
