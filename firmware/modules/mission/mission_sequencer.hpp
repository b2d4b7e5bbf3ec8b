#pragma once
#include <cstdint>

#include "firmware/msg/mission_phase.hpp"
#include "firmware/msg/vehicle_command.hpp"

namespace mission {

// Hands the vehicle from phase to phase. The full mission is
//   Takeoff -> Waypoints -> SonarLanding -> Retakeoff -> TargetFollowing -> Done;
// a phase started alone from the console takes off first when the vehicle is on the ground, then
// runs that phase, then Done. A phase module reports done/failed for the phase_seq it was started
// with, so a late report from an earlier run is never mistaken for the current one.
class MissionSequencer {
public:
    struct Inputs {
        uint64_t now_us = 0;
        bool armed = false;
        bool landed = true;
        bool takeoff_done = false;
        bool in_takeoff = false;  // vehicle_status.mode == Takeoff
        bool in_offboard = false;
        // The newest report of the active phase module.
        uint32_t report_seq = 0;
        bool report_done = false;
        bool report_failed = false;
        bool goto_reached = false;  // position controller's goal_reached, for GotoPosition
    };
    struct Outputs {
        msg::VehicleCommand::Command command = msg::VehicleCommand::Command::None;
        float command_param = 0.f;
    };

    void set_takeoff_height(float h) { takeoff_height_m_ = h; }
    void set_retakeoff_delay(float s) { retakeoff_delay_us_ = static_cast<uint64_t>(s * 1e6f); }
    void start_full(uint64_t now_us);
    void start_phase(msg::MissionPhase phase, uint64_t now_us, bool airborne);
    void abort(uint64_t now_us);
    // A failsafe's Hold: the active phase stops (its module goes quiet, the sequencer commands
    // nothing) and comes back, from its start, on resume(). A failsafe that ends the mission
    // (Return, Land, ...) fails it.
    void suspend(uint64_t now_us);
    void resume(uint64_t now_us);
    void fail(uint64_t now_us);
    Outputs update(const Inputs& in);

    msg::MissionPhase phase() const { return phase_; }
    uint32_t phase_seq() const { return seq_; }
    uint64_t phase_start_us() const { return phase_start_us_; }
    bool full_mission() const { return full_; }

private:
    void enter(msg::MissionPhase p, uint64_t now_us);
    void next(uint64_t now_us);

    msg::MissionPhase phase_ = msg::MissionPhase::Idle;
    msg::MissionPhase single_ = msg::MissionPhase::Idle;     // the phase a console start asked for
    msg::MissionPhase suspended_ = msg::MissionPhase::Idle;  // the phase a failsafe interrupted
    bool full_ = false;
    uint32_t seq_ = 0;
    uint64_t phase_start_us_ = 0;
    float takeoff_height_m_ = 5.f;
    uint64_t retakeoff_delay_us_ = 3000000;
};

}  // namespace mission
