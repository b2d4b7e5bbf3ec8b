#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/estimator/nav_estimator.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/msg/distance_sensor.hpp"
#include "firmware/msg/estimator_status.hpp"
#include "firmware/msg/sensor_imu.hpp"
#include "firmware/msg/sensor_mag.hpp"
#include "firmware/msg/sensor_position_fix.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_land_detected.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "hal/clock.hpp"
#include "firmware/modules/base_rate.hpp"
#include "firmware/modules/module_context.hpp"

namespace estimator {

// The estimator task: feeds every IMU sample, position fix and magnetometer sample to the
// navigation filter (NavEstimator) and publishes vehicle_attitude, vehicle_local_position and
// estimator_status after each IMU sample. Samples with non-finite values, or an IMU time step
// outside (0, 50 ms], are counted and skipped.
class EstimatorModule {
public:
    // Every parameter of the module, named as the table in the .cpp names it.
    struct Params {
        core::FloatParam gyr_noise;    // EST_GYR_NOISE
        core::FloatParam acc_noise;    // EST_ACC_NOISE
        core::FloatParam gb_noise;     // EST_GB_NOISE
        core::FloatParam ab_noise;     // EST_AB_NOISE
        core::FloatParam pos_noise;    // EST_POS_NOISE
        core::FloatParam vel_noise;    // EST_VEL_NOISE
        core::FloatParam hdg_noise;    // EST_HDG_NOISE
        core::FloatParam pos_gate;     // EST_POS_GATE
        core::FloatParam vel_gate;     // EST_VEL_GATE
        core::FloatParam hdg_gate;     // EST_HDG_GATE
        core::FloatParam fix_delay;    // EST_FIX_DELAY
        core::FloatParam reset_time;   // EST_RESET_TIME
        core::FloatParam cov_dt;       // EST_COV_DT
        core::IntParam mag_en;         // EST_MAG_EN
        core::FloatParam mag_decl;     // EST_MAG_DECL
        core::FloatParam mag_xoff;     // CAL_MAG_XOFF
        core::FloatParam mag_yoff;     // CAL_MAG_YOFF
        core::FloatParam mag_zoff;     // CAL_MAG_ZOFF
        core::FloatParam align_time;   // EST_ALIGN_TIME
        core::FloatParam gb_init;      // EST_GB_INIT
        core::FloatParam ab_init;      // EST_AB_INIT
        core::FloatParam acc_clip;     // EST_ACC_CLIP
        core::FloatParam clip_noise;   // EST_CLIP_NOISE
        core::FloatParam gap_noise;    // EST_GAP_NOISE
        core::FloatParam gap_hagl;     // EST_GAP_HAGL
        core::FloatParam mag_str;      // EST_MAG_STR
        core::FloatParam mag_incl;     // EST_MAG_INCL
        core::FloatParam mag_str_tol;  // EST_MAG_STR_TOL
        core::FloatParam mag_inc_tol;  // EST_MAG_INC_TOL
        core::FloatParam mag_clean;    // EST_MAG_CLEAN
    };

    static constexpr uint16_t kRateHz = modules::kBaseRateHz;  // every tick

    explicit EstimatorModule(const modules::ModuleContext& context);
    bool init();
    void update();
    uint32_t rejected() const { return rejected_; }
    const NavEstimator& nav() const { return nav_; }

private:
    void configure();
    void read_fix();
    void read_mag();
    // Near a surface: the sonar's latest real reading within EST_GAP_HAGL, taken less than a
    // second ago (below its minimum range it reads nothing, so the last one stands), or landed.
    bool near_surface(uint64_t now_us);
    void publish(uint64_t now_us);

    core::Subscription<msg::SensorImu> imu_;
    core::Subscription<msg::SensorPositionFix> fix_;
    core::Subscription<msg::SensorMag> mag_;
    core::Subscription<msg::DistanceSensor> sonar_;
    core::Subscription<msg::VehicleLandDetected> land_;
    core::Topic<msg::VehicleAttitude>& attitude_;
    core::Topic<msg::VehicleLocalPosition>& position_;
    core::Topic<msg::EstimatorStatus>& status_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    core::ParamBinding params_;
    Params p_;
    NavEstimator nav_;
    Eigen::Vector3f mag_offset_ = Eigen::Vector3f::Zero();
    uint64_t last_imu_us_ = 0;
    msg::LastEcho surface_;
    uint32_t rejected_ = 0;
};

}  // namespace estimator
