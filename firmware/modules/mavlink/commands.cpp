#include "firmware/modules/mavlink/commands.hpp"

#include <cmath>

namespace mavlink_link {

CommandDecision decide(const mavlink::CommandLong& c) {
    using VC = msg::VehicleCommand::Command;
    using MR = msg::MissionCommand::Request;
    using Phase = msg::MissionPhase;
    CommandDecision d;
    d.result = kResultAccepted;
    auto phase = [&d](Phase p) {
        d.mission.request = MR::StartPhase;
        d.mission.phase = p;
    };
    switch (c.command) {
        case cmd::kComponentArmDisarm:
            if (c.param[0] == 1.f) {
                d.vehicle = VC::Arm;
            } else if (c.param[0] == 0.f) {
                d.vehicle = VC::Disarm;
            } else {
                d.result = kResultDenied;
                d.reason = "arm: param1 must be 0 or 1";
            }
            break;
        case cmd::kNavTakeoff:
            // param7 is the height above the take-off point: this vehicle flies in local NED.
            if (!(c.param[6] > 0.f) || !std::isfinite(c.param[6])) {
                d.result = kResultDenied;
                d.reason = "takeoff: param7 (height, m) must be > 0";
            } else {
                d.vehicle = VC::Takeoff;
                d.vehicle_param = c.param[6];
            }
            break;
        case cmd::kNavLand: d.vehicle = VC::Land; break;
        case cmd::kMissionStart: d.mission.request = MR::FullMission; break;
        case cmd::kUserWaypoints: phase(Phase::Waypoints); break;
        case cmd::kUserSonarLanding: phase(Phase::SonarLanding); break;
        case cmd::kUserTargetFollowing: phase(Phase::TargetFollowing); break;
        case cmd::kUserAbort: d.mission.request = MR::Abort; break;
        case cmd::kUserGotoPosition:
            if (!std::isfinite(c.param[4]) || !std::isfinite(c.param[5]) || !std::isfinite(c.param[6])) {
                d.result = kResultDenied;
                d.reason = "goto: params 5-7 (N, E, D in m) must be numbers";
                break;
            }
            phase(Phase::GotoPosition);
            for (int i = 0; i < 3; ++i) d.mission.position_m[i] = c.param[4 + i];
            break;
        default: d.result = kResultUnsupported; break;
    }
    return d;
}

}  // namespace mavlink_link
