#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/core/console.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/failsafe/condition_monitor.hpp"
#include "firmware/modules/failsafe/failsafe_policy.hpp"
#include "firmware/modules/failsafe/frozen_reading.hpp"
#include "firmware/modules/failsafe/return_planner.hpp"
#include "firmware/modules/module_context.hpp"
#include "hal/can_network.hpp"

namespace failsafe {

// The failsafe task: watches the vehicle's health (ConditionMonitor), decides (FailsafePolicy),
// and carries the action out: Hold, Land and Descend through vehicle_command, Return by its own
// position setpoints (ReturnPlanner) then Land, Disarm once on the ground. It publishes
// failsafe_status, which the mission obeys (paused, or ended); each trigger and clearance is a
// log line and an entry of events(), and `failsafe` on the console shows the table.
class FailsafeModule {
public:
    struct Params {
        // Per condition, in msg::FailsafeCondition's order: its action and hold-off time.
        core::IntParam nav_act, sonar_act, target_act, gimbal_act, can_act, fence_act, att_act, bat_low_act,
            bat_crit_act, mission_act;
        core::FloatParam nav_hold, sonar_hold, target_hold, gimbal_hold, can_hold, fence_hold, att_hold, bat_low_hold,
            bat_crit_hold, mission_hold;
        core::FloatParam fix_tmo;         // FS_POS_TMO
        core::FloatParam sonar_tmo;       // FS_SON_TMO
        core::FloatParam sonar_stuck;     // FS_SON_STUCK
        core::FloatParam sonar_stuck_dz;  // FS_SON_STK_DZ
        core::FloatParam target_tmo;      // FS_TGT_TMO
        core::FloatParam fence_r;         // FS_FENCE_R
        core::FloatParam fence_alt;       // FS_FENCE_ALT
        core::FloatParam att_err;         // FS_ATT_ERR
        core::FloatParam bat_low;         // FS_BAT_LOW
        core::FloatParam bat_crit;        // FS_BAT_CRIT
        core::FloatParam rtl_alt;         // FS_RTL_ALT
        core::FloatParam rtl_speed;       // FS_RTL_SPD
        core::FloatParam descend_speed;   // FS_DESC_SPD
    };
    // 8 bytes: the time in milliseconds (49 days) keeps the log small on the board.
    struct Event {
        uint32_t time_ms = 0;
        msg::FailsafeCondition condition = msg::FailsafeCondition::Navigation;
        msg::FailsafeAction action = msg::FailsafeAction::None;  // the rule's action when triggered
        bool cleared = false;                                    // false: triggered
    };
    static constexpr size_t kMaxEvents = 16;
    static constexpr uint16_t kRateHz = 20;

    explicit FailsafeModule(const modules::ModuleContext& context);
    bool init();
    // The node table, for the heartbeat condition (null on a board without a CAN network).
    void attach(const hal::CanNetworkStatus* can) { can_ = can; }
    void update();

    core::ConsoleCommand console_command();
    const Event* events() const { return events_; }
    size_t event_count() const { return event_count_; }  // past kMaxEvents only counted

private:
    static bool run(void* context, const core::Args& args, core::Printer& out);
    void configure();
    ConditionMonitor::Inputs sense(uint64_t now);
    void record(uint64_t now, const FailsafePolicy::Outputs& out);
    void act(uint64_t now, msg::FailsafeAction action, bool airborne);
    void command(uint64_t now, msg::VehicleCommand::Command c, float param = 0.f);

    core::Subscription<msg::VehicleStatus> vehicle_status_;
    core::Subscription<msg::VehicleLandDetected> land_;
    core::Subscription<msg::EstimatorStatus> estimator_;
    core::Subscription<msg::SensorPositionFix> fix_;
    core::Subscription<msg::DistanceSensor> sonar_;
    core::Subscription<msg::TargetPositionNedFiltered> track_;
    core::Subscription<msg::GimbalStatus> gimbal_;
    core::Subscription<msg::VehicleLocalPosition> position_;
    core::Subscription<msg::VehicleAttitude> attitude_;
    core::Subscription<msg::AttitudeSetpoint> attitude_sp_;
    core::Subscription<msg::BatteryStatus> battery_;
    core::Subscription<msg::MissionStatus> mission_;
    core::Topic<msg::FailsafeStatus>& status_;
    core::Topic<msg::VehicleCommand, 8>& vehicle_command_;
    core::Topic<msg::PositionSetpoint>& setpoint_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    const hal::CanNetworkStatus* can_ = nullptr;
    core::ParamBinding params_;
    Params p_;
    ConditionMonitor monitor_;
    FrozenReading sonar_frozen_;
    FailsafePolicy policy_;
    ReturnPlanner::Config return_config_;
    ReturnPlanner return_;
    float descend_speed_ = 0.7f;

    uint64_t fix_seen_us_ = 0, sonar_seen_us_ = 0, attitude_sp_seen_us_ = 0;
    uint32_t phase_seq_ = 0;
    uint32_t corrections_at_phase_start_ = 0;
    bool mission_failed_seen_ = false;  // the mission's phase is Failed ...
    bool mission_gave_up_ = false;      // ... and no failsafe action had ended it
    bool home_set_ = false;
    float home_[3] = {};
    msg::FailsafeAction acting_ = msg::FailsafeAction::None;
    Event events_[kMaxEvents];
    size_t event_count_ = 0;
};

}  // namespace failsafe
