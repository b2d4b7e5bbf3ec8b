#pragma once
#include <cstdint>

#include "firmware/mavlink/messages.hpp"
#include "firmware/msg/mission_command.hpp"
#include "firmware/msg/vehicle_command.hpp"

namespace mavlink_link {

// MAV_CMD values this vehicle answers (common.xml), and its own user commands for the mission's
// phases (MAV_CMD_USER_1..5, which common.xml leaves to the vehicle).
namespace cmd {
constexpr uint16_t kNavLand = 21;
constexpr uint16_t kNavTakeoff = 22;
constexpr uint16_t kMissionStart = 300;
constexpr uint16_t kComponentArmDisarm = 400;
constexpr uint16_t kUserWaypoints = 31010;        // MAV_CMD_USER_1: `dronecourse waypoint_navigation`
constexpr uint16_t kUserSonarLanding = 31011;     // MAV_CMD_USER_2: `dronecourse sonar_landing`
constexpr uint16_t kUserTargetFollowing = 31012;  // MAV_CMD_USER_3: `dronecourse target_following`
constexpr uint16_t kUserGotoPosition = 31013;     // MAV_CMD_USER_4: `dronecourse pos X Y Z` (params 5-7, NED m)
constexpr uint16_t kUserAbort = 31014;            // MAV_CMD_USER_5: `dronecourse abort`
}  // namespace cmd

// MAV_RESULT
constexpr uint8_t kResultAccepted = 0;
constexpr uint8_t kResultDenied = 2;
constexpr uint8_t kResultUnsupported = 3;

// What a COMMAND_LONG asks: the vehicle command or mission command to publish (None for neither),
// the COMMAND_ACK result, and a reason when denied. The same topics the console's `dronecourse`
// command and the mission module publish, so a ground station drives the vehicle by the paths
// that are already flown and tested.
struct CommandDecision {
    msg::VehicleCommand::Command vehicle = msg::VehicleCommand::Command::None;
    float vehicle_param = 0.f;
    msg::MissionCommand mission;  // request None: nothing for the mission
    uint8_t result = kResultUnsupported;
    const char* reason = nullptr;
};

CommandDecision decide(const mavlink::CommandLong& c);

}  // namespace mavlink_link
