// COMMAND_LONG -> the vehicle's command topics and the ACK's result.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/modules/mavlink/commands.hpp"

using namespace mavlink_link;
using VC = msg::VehicleCommand::Command;
using MR = msg::MissionCommand::Request;

namespace {
mavlink::CommandLong command(uint16_t id, float p1 = 0.f, float p7 = 0.f) {
    mavlink::CommandLong c;
    c.command = id;
    c.param[0] = p1;
    c.param[6] = p7;
    return c;
}
}  // namespace

TEST(MavlinkCommands, ArmDisarm) {
    CommandDecision d = decide(command(cmd::kComponentArmDisarm, 1.f));
    EXPECT_EQ(d.result, kResultAccepted);
    EXPECT_EQ(d.vehicle, VC::Arm);
    EXPECT_EQ(decide(command(cmd::kComponentArmDisarm, 0.f)).vehicle, VC::Disarm);
    d = decide(command(cmd::kComponentArmDisarm, 2.f));
    EXPECT_EQ(d.result, kResultDenied);
    EXPECT_EQ(d.vehicle, VC::None);
    EXPECT_NE(d.reason, nullptr);
}

TEST(MavlinkCommands, TakeoffNeedsAHeight) {
    CommandDecision d = decide(command(cmd::kNavTakeoff, 0.f, 6.5f));
    EXPECT_EQ(d.vehicle, VC::Takeoff);
    EXPECT_EQ(d.vehicle_param, 6.5f);
    EXPECT_EQ(decide(command(cmd::kNavTakeoff, 0.f, 0.f)).result, kResultDenied);
    EXPECT_EQ(decide(command(cmd::kNavTakeoff, 0.f, NAN)).result, kResultDenied);
}

TEST(MavlinkCommands, MissionAndItsPhases) {
    EXPECT_EQ(decide(command(cmd::kNavLand)).vehicle, VC::Land);
    EXPECT_EQ(decide(command(cmd::kMissionStart)).mission.request, MR::FullMission);
    CommandDecision d = decide(command(cmd::kUserSonarLanding));
    EXPECT_EQ(d.mission.request, MR::StartPhase);
    EXPECT_EQ(d.mission.phase, msg::MissionPhase::SonarLanding);
    EXPECT_EQ(decide(command(cmd::kUserWaypoints)).mission.phase, msg::MissionPhase::Waypoints);
    EXPECT_EQ(decide(command(cmd::kUserTargetFollowing)).mission.phase, msg::MissionPhase::TargetFollowing);
    EXPECT_EQ(decide(command(cmd::kUserAbort)).mission.request, MR::Abort);
    mavlink::CommandLong go = command(cmd::kUserGotoPosition);
    go.param[4] = 1.f;
    go.param[5] = 2.f;
    go.param[6] = -3.f;
    d = decide(go);
    EXPECT_EQ(d.mission.phase, msg::MissionPhase::GotoPosition);
    EXPECT_EQ(d.mission.position_m[2], -3.f);
}

TEST(MavlinkCommands, UnknownIsUnsupportedAndDoesNothing) {
    CommandDecision d = decide(command(512));  // MAV_CMD_REQUEST_MESSAGE: not implemented here
    EXPECT_EQ(d.result, kResultUnsupported);
    EXPECT_EQ(d.vehicle, VC::None);
    EXPECT_EQ(d.mission.request, MR::None);
}
