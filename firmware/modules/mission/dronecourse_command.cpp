#include "firmware/modules/mission/dronecourse_command.hpp"

#include <cstring>

namespace mission {

namespace {
constexpr const char* kUsage =
    "dronecourse pos X Y Z | waypoint_navigation | sonar_landing | gimbal PITCH YAW | gimbal auto | "
    "target_following | mission | abort";

bool is(const char* a, const char* b) { return std::strcmp(a, b) == 0; }
}  // namespace

core::ConsoleCommand DronecourseCommand::console_command() {
    return core::ConsoleCommand{"dronecourse", kUsage, &DronecourseCommand::run, this};
}

bool DronecourseCommand::run(void* context, const core::Args& args, core::Printer& out) {
    DronecourseCommand& self = *static_cast<DronecourseCommand*>(context);
    if (args.count < 2) {
        out.printf("usage: %s\n", kUsage);
        return false;
    }
    const char* sub = args.word[1];
    msg::MissionCommand mc;
    mc.timestamp_us = self.clock.now_us();
    mc.request = msg::MissionCommand::Request::StartPhase;
    if (is(sub, "pos")) {
        float xyz[3];
        if (args.count != 5 || !core::parse_float(args.word[2], xyz[0]) || !core::parse_float(args.word[3], xyz[1]) ||
            !core::parse_float(args.word[4], xyz[2])) {
            out.print("usage: dronecourse pos X Y Z (local NED metres, Z negative is up)\n");
            return false;
        }
        mc.phase = msg::MissionPhase::GotoPosition;
        for (int i = 0; i < 3; ++i) mc.position_m[i] = xyz[i];
        out.printf("going to (%.2f, %.2f, %.2f)\n", static_cast<double>(xyz[0]), static_cast<double>(xyz[1]),
                   static_cast<double>(xyz[2]));
    } else if (is(sub, "waypoint_navigation") && args.count == 2) {
        mc.phase = msg::MissionPhase::Waypoints;
    } else if (is(sub, "sonar_landing") && args.count == 2) {
        mc.phase = msg::MissionPhase::SonarLanding;
    } else if (is(sub, "target_following") && args.count == 2) {
        mc.phase = msg::MissionPhase::TargetFollowing;
    } else if (is(sub, "mission") && args.count == 2) {
        mc.request = msg::MissionCommand::Request::FullMission;
    } else if (is(sub, "abort") && args.count == 2) {
        mc.request = msg::MissionCommand::Request::Abort;
    } else if (is(sub, "gimbal")) {
        msg::GimbalRequest g;
        g.timestamp_us = mc.timestamp_us;
        if (args.count == 3 && is(args.word[2], "auto")) {
            g.automatic = true;
            out.print("gimbal: automatic\n");
        } else if (args.count == 4 && core::parse_float(args.word[2], g.pitch_rad) &&
                   core::parse_float(args.word[3], g.yaw_rad)) {
            out.printf("gimbal: pitch %.3f rad, yaw %.3f rad\n", static_cast<double>(g.pitch_rad),
                       static_cast<double>(g.yaw_rad));
        } else {
            out.print("usage: dronecourse gimbal PITCH YAW (rad) | dronecourse gimbal auto\n");
            return false;
        }
        self.gimbal.publish(g);
        return true;
    } else {
        out.printf("usage: %s\n", kUsage);
        return false;
    }
    self.mission.publish(mc);
    if (mc.request == msg::MissionCommand::Request::StartPhase && mc.phase != msg::MissionPhase::GotoPosition) {
        out.printf("starting %s\n", msg::phase_name(mc.phase));
    } else if (mc.request == msg::MissionCommand::Request::FullMission) {
        out.print("starting the whole mission\n");
    }
    return true;
}

}  // namespace mission
