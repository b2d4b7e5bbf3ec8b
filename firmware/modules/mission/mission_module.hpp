#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/mission/mission_sequencer.hpp"
#include "firmware/modules/param_cache.hpp"
#include "firmware/msg/mission_command.hpp"
#include "firmware/msg/mission_status.hpp"
#include "firmware/msg/phase_report.hpp"
#include "firmware/msg/position_control_status.hpp"
#include "firmware/msg/position_setpoint.hpp"
#include "firmware/msg/vehicle_command.hpp"
#include "firmware/msg/vehicle_land_detected.hpp"
#include "firmware/msg/vehicle_status.hpp"
#include "hal/clock.hpp"

namespace mission {

// The mission task: takes mission_command (the console's `dronecourse ...`), runs the
// MissionSequencer on vehicle_status and the phase modules' reports, publishes mission_status,
// the take-off/offboard commands, and in GotoPosition the console's position as position_setpoint.
class MissionModule {
public:
    static constexpr uint16_t kRateHz = 10;

    struct Topics {
        const core::Topic<msg::MissionCommand>& command_in;
        const core::Topic<msg::VehicleStatus>& status;
        const core::Topic<msg::VehicleLandDetected>& land_detected;
        const core::Topic<msg::PositionControlStatus>& position_control;
        const core::Topic<msg::PhaseReport>& trajectory;
        const core::Topic<msg::PhaseReport>& sonar_landing;
        const core::Topic<msg::PhaseReport>& follower;
        core::Topic<msg::MissionStatus>& mission_status;
        core::Topic<msg::VehicleCommand, 8>& vehicle_command;
        core::Topic<msg::PositionSetpoint>& setpoint;
    };

    MissionModule(const Topics& topics, core::ParamRegistry& params, const hal::Clock& clock);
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
    core::Topic<msg::MissionStatus>& mission_status_;
    core::Topic<msg::VehicleCommand, 8>& vehicle_command_;
    core::Topic<msg::PositionSetpoint>& setpoint_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    modules::ParamTable table_;
    core::ParamHandle handles_[2];
    MissionSequencer sequencer_;
    float goto_[3] = {};
    bool hold_goto_ = false;
    msg::MissionPhase last_phase_ = msg::MissionPhase::Idle;
};

}  // namespace mission
