#include "firmware/modules/mission/mission_sequencer.hpp"

namespace mission {

using msg::MissionPhase;
using Command = msg::VehicleCommand::Command;

void MissionSequencer::enter(MissionPhase p, uint64_t now_us) {
    phase_ = p;
    ++seq_;
    phase_start_us_ = now_us;
}

void MissionSequencer::start_full(uint64_t now_us) {
    full_ = true;
    single_ = MissionPhase::Idle;
    enter(MissionPhase::Takeoff, now_us);
}

void MissionSequencer::start_phase(MissionPhase phase, uint64_t now_us, bool airborne) {
    full_ = false;
    single_ = phase;
    enter(airborne ? phase : MissionPhase::Takeoff, now_us);
}

void MissionSequencer::abort(uint64_t now_us) {
    full_ = false;
    single_ = MissionPhase::Idle;
    enter(MissionPhase::Idle, now_us);
}

namespace {
bool running(MissionPhase p) {
    return p != MissionPhase::Idle && p != MissionPhase::Done && p != MissionPhase::Failed &&
           p != MissionPhase::Failsafe;
}
}  // namespace

void MissionSequencer::suspend(uint64_t now_us) {
    if (!running(phase_)) return;
    suspended_ = phase_;
    enter(MissionPhase::Failsafe, now_us);
}

void MissionSequencer::resume(uint64_t now_us) {
    if (phase_ == MissionPhase::Failsafe) enter(suspended_, now_us);
}

void MissionSequencer::fail(uint64_t now_us) {
    if (running(phase_) || phase_ == MissionPhase::Failsafe) enter(MissionPhase::Failed, now_us);
}

void MissionSequencer::next(uint64_t now_us) {
    if (!full_) {
        // Alone: the take-off leads into the asked phase; after it, done.
        if (phase_ == MissionPhase::Takeoff && single_ != MissionPhase::Idle && single_ != MissionPhase::Takeoff) {
            enter(single_, now_us);
        } else {
            enter(MissionPhase::Done, now_us);
        }
        return;
    }
    switch (phase_) {
        case MissionPhase::Takeoff: enter(MissionPhase::Waypoints, now_us); break;
        case MissionPhase::Waypoints: enter(MissionPhase::SonarLanding, now_us); break;
        case MissionPhase::SonarLanding: enter(MissionPhase::Retakeoff, now_us); break;
        case MissionPhase::Retakeoff: enter(MissionPhase::TargetFollowing, now_us); break;
        case MissionPhase::TargetFollowing:  // the last phase: done
        default: enter(MissionPhase::Done, now_us); break;
    }
}

MissionSequencer::Outputs MissionSequencer::update(const Inputs& in) {
    Outputs out;
    const bool report_is_current = in.report_seq == seq_;
    switch (phase_) {
        case MissionPhase::Idle:
        case MissionPhase::Done:
        case MissionPhase::Failed:
        case MissionPhase::Failsafe:  // the failsafe module commands the vehicle
            break;
        case MissionPhase::Retakeoff:
            // Rest on the platform first: a landing counts once the vehicle has stayed down,
            // disarmed, for a moment.
            if (in.now_us - phase_start_us_ < retakeoff_delay_us_) break;
            // fall through
        case MissionPhase::Takeoff:
            // Repeated until the control module is in take-off: commands are idempotent, so a
            // lost one costs a cycle, not the mission.
            if (in.takeoff_done && !in.in_takeoff && in.armed && in.now_us > phase_start_us_) {
                next(in.now_us);
            } else if (!in.in_takeoff) {
                out.command = Command::Takeoff;
                out.command_param = takeoff_height_m_;
            }
            break;
        case MissionPhase::GotoPosition:
            if (!in.in_offboard) out.command = Command::Offboard;
            if (in.goto_reached && in.now_us - phase_start_us_ > 1000000u) next(in.now_us);
            break;
        case MissionPhase::Waypoints:
        case MissionPhase::TargetFollowing:
            if (!in.in_offboard && in.armed) out.command = Command::Offboard;
            if (report_is_current && in.report_failed) enter(MissionPhase::Failed, in.now_us);
            else if (report_is_current && in.report_done) next(in.now_us);
            break;
        case MissionPhase::SonarLanding:
            // The sonar landing module owns the vehicle's mode (offboard search, then land).
            if (report_is_current && in.report_failed) enter(MissionPhase::Failed, in.now_us);
            else if (report_is_current && in.report_done) next(in.now_us);
            break;
    }
    return out;
}

}  // namespace mission
