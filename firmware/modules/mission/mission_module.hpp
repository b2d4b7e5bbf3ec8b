#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/mission/mission_sequencer.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/msg/failsafe_status.hpp"
#include "firmware/msg/mission_command.hpp"
#include "firmware/msg/mission_status.hpp"
#include "firmware/msg/phase_report.hpp"
#include "firmware/msg/position_control_status.hpp"
#include "firmware/msg/position_setpoint.hpp"
#include "firmware/msg/vehicle_command.hpp"
#include "firmware/msg/vehicle_land_detected.hpp"
#include "firmware/msg/vehicle_status.hpp"
#include "hal/clock.hpp"
#include "firmware/modules/module_context.hpp"

namespace mission {

// The mission task: takes mission_command (the console's `dronecourse ...`), runs the
// MissionSequencer on vehicle_status and the phase modules' reports, publishes mission_status,
// the take-off/offboard commands, and in GotoPosition the console's position as position_setpoint.
class MissionModule {
public:
    // Every parameter of the module, named as the table in the .cpp names it.
    struct Params {
        core::FloatParam tko_height;  // MIS_TKO_HEIGHT
        core::FloatParam land_dwell;  // MIS_LAND_DWELL
    };

    static constexpr uint16_t kRateHz = 10;

    explicit MissionModule(const modules::ModuleContext& context);
    bool init();
    void update();
    const MissionSequencer& sequencer() const { return sequencer_; }

private:
    core::Subscription<msg::MissionCommand> command_in_;
    core::Subscription<msg::VehicleStatus> status_;
    core::Subscription<msg::VehicleLandDetected> land_;
    core::Subscription<msg::PositionControlStatus> position_control_;
    core::Subscription<msg::PhaseReport> trajectory_;
    core::Subscription<msg::PhaseReport> sonar_landing_;
    core::Subscription<msg::PhaseReport> follower_;
    core::Subscription<msg::FailsafeStatus> failsafe_;
    core::Topic<msg::MissionStatus>& mission_status_;
    core::Topic<msg::VehicleCommand, 8>& vehicle_command_;
    core::Topic<msg::PositionSetpoint>& setpoint_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    core::ParamBinding params_;
    Params p_;
    MissionSequencer sequencer_;
    float goto_[3] = {};
    bool hold_goto_ = false;
    msg::MissionPhase last_phase_ = msg::MissionPhase::Idle;
};

}  // namespace mission
