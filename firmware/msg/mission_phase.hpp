#pragma once
#include <cstdint>

namespace msg {

// The mission's phases. Each phase module acts only while mission_status says its phase is
// active, and reports done in its own status topic; the mission module hands over.
enum class MissionPhase : uint8_t {
    Idle = 0,
    Takeoff,
    GotoPosition,  // `dronecourse pos X Y Z`
    Waypoints,
    SonarLanding,
    Retakeoff,
    TargetFollowing,
    Done,
    Failed,
    Failsafe,  // paused by a failsafe Hold; the interrupted phase resumes when it clears
};

inline const char* phase_name(MissionPhase p) {
    switch (p) {
        case MissionPhase::Idle: return "idle";
        case MissionPhase::Takeoff: return "takeoff";
        case MissionPhase::GotoPosition: return "goto_position";
        case MissionPhase::Waypoints: return "waypoints";
        case MissionPhase::SonarLanding: return "sonar_landing";
        case MissionPhase::Retakeoff: return "retakeoff";
        case MissionPhase::TargetFollowing: return "target_following";
        case MissionPhase::Done: return "done";
        case MissionPhase::Failed: return "failed";
        case MissionPhase::Failsafe: return "failsafe";
    }
    return "?";
}

}  // namespace msg
