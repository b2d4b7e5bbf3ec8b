#pragma once
#include "firmware/core/console.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/msg/gimbal_request.hpp"
#include "firmware/msg/mission_command.hpp"
#include "hal/clock.hpp"

namespace mission {

// The course's console command:
//   dronecourse pos X Y Z | waypoint_navigation | sonar_landing | gimbal PITCH YAW | gimbal auto |
//   target_following | mission | abort
// It only publishes mission_command / gimbal_request: the mission and gimbal modules act on them.
struct DronecourseCommand {
    core::Topic<msg::MissionCommand>& mission;
    core::Topic<msg::GimbalRequest>& gimbal;
    const hal::Clock& clock;

    static bool run(void* context, const core::Args& args, core::Printer& out);
    core::ConsoleCommand console_command();
};

}  // namespace mission
