#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/following/follower_logic.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/msg/distance_sensor.hpp"
#include "firmware/msg/failsafe_status.hpp"
#include "firmware/msg/gimbal_request.hpp"
#include "firmware/msg/mission_status.hpp"
#include "firmware/msg/phase_report.hpp"
#include "firmware/msg/position_setpoint.hpp"
#include "firmware/msg/target_position_ned_filtered.hpp"
#include "firmware/msg/vehicle_command.hpp"
#include "firmware/msg/vehicle_land_detected.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "firmware/msg/vehicle_status.hpp"
#include "hal/clock.hpp"
#include "firmware/modules/module_context.hpp"

namespace following {

// The target follower task: active in the mission's TargetFollowing phase. Runs FollowerLogic on
// the filtered target, the vehicle's position and the sonar; publishes position_setpoint (with the
// target's velocity as feed-forward), gimbal_request (sweep while searching, automatic otherwise),
// Offboard/Disarm commands, and follower_status.
class FollowingModule {
public:
    // Every parameter of the module, named as the table in the .cpp names it.
    struct Params {
        core::FloatParam search_h;     // FOL_SEARCH_H
        core::FloatParam height;       // FOL_HEIGHT
        core::FloatParam land_h;       // FOL_LAND_H
        core::FloatParam desc_speed;   // FOL_DESC_SPEED
        core::FloatParam var_gate;     // FOL_VAR_GATE
        core::FloatParam stale_time;   // FOL_STALE_TIME
        core::FloatParam sonar_step;   // FOL_SONAR_STEP
        core::FloatParam follow_time;  // FOL_FOLLOW_TIME
        core::FloatParam max_speed;    // FOL_MAX_SPEED
        core::FloatParam max_accel;    // FOL_MAX_ACCEL
        core::FloatParam lead_time;    // FOL_LEAD_TIME
        core::FloatParam gate_r_hi;    // FOL_GATE_R_HI
        core::FloatParam gate_r_lo;    // FOL_GATE_R_LO
        core::FloatParam gate_v_hi;    // FOL_GATE_V_HI
        core::FloatParam gate_v_lo;    // FOL_GATE_V_LO
        core::FloatParam int_gain;     // FOL_INT_GAIN
        core::FloatParam var_v_gate;   // FOL_VAR_V_GATE
        core::FloatParam gate_var;     // FOL_GATE_VAR
        core::IntParam acc_ff;         // FOL_ACC_FF
        core::IntParam commit_dr;      // FOL_COMMIT_DR
        core::IntParam face;           // FOL_FACE
        core::FloatParam face_rate;    // FOL_FACE_RATE
        core::FloatParam pursue_rng;   // FOL_PURSUE_RNG
        core::FloatParam pursue_time;  // FOL_PURSUE_TIME
        core::FloatParam pos_gain;     // POS_GAIN, another module's (kUses)
    };

    static constexpr uint16_t kRateHz = 50;
    // What follower_status's progress[] carries: the commanded height above the bed, and the
    // number of descents aborted since the phase started (a float that counts exactly).
    static constexpr int kProgressHeight = 0;
    static constexpr int kProgressAborts = 1;

    explicit FollowingModule(const modules::ModuleContext& context);
    bool init();
    void update();
    const FollowerLogic& logic() const { return logic_; }

private:
    core::Subscription<msg::MissionStatus> mission_;
    core::Subscription<msg::TargetPositionNedFiltered> target_;
    core::Subscription<msg::VehicleLocalPosition> position_;
    core::Subscription<msg::DistanceSensor> sonar_;
    core::Subscription<msg::VehicleLandDetected> land_;
    core::Subscription<msg::VehicleStatus> status_;
    core::Subscription<msg::FailsafeStatus> failsafe_;
    core::Topic<msg::PositionSetpoint>& setpoint_;
    core::Topic<msg::GimbalRequest>& gimbal_;
    core::Topic<msg::VehicleCommand, 8>& command_;
    core::Topic<msg::PhaseReport>& report_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    core::ParamBinding params_;
    Params p_;
    FollowerLogic logic_;
    uint32_t active_seq_ = 0;
    bool active_ = false;
    bool last_gimbal_auto_ = false;
    bool gimbal_sent_ = false;
};

}  // namespace following
