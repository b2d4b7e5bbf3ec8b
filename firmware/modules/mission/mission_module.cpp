#include "firmware/modules/mission/mission_module.hpp"

#include <cmath>

#include "firmware/core/log.hpp"

namespace mission {

namespace {
constexpr core::ParamField<MissionModule::Params> kParams[] = {
    core::param(&MissionModule::Params::tko_height, "MIS_TKO_HEIGHT", 5.f, 1.f, 100.f, "m", "take-off height above the starting point"),
    core::param(&MissionModule::Params::land_dwell, "MIS_LAND_DWELL", 3.f, 0.f, 60.f, "s", "rest on the platform before taking off again"),
};
}  // namespace

MissionModule::MissionModule(const modules::ModuleContext& c)
    : command_in_(c.topics.mission_command), status_(c.topics.vehicle_status), land_(c.topics.vehicle_land_detected),
      position_control_(c.topics.position_control_status), trajectory_(c.topics.trajectory_status),
      sonar_landing_(c.topics.sonar_landing_status), follower_(c.topics.follower_status),
      failsafe_(c.topics.failsafe_status),
      mission_status_(c.topics.mission_status), vehicle_command_(c.topics.vehicle_command),
      setpoint_(c.topics.position_setpoint), registry_(c.params), clock_(c.clock) {}

bool MissionModule::init() { return params_.add(registry_, kParams, p_); }

void MissionModule::update() {
    const uint64_t now = clock_.now_us();
    sequencer_.set_takeoff_height(params_.get(p_.tko_height));
    sequencer_.set_retakeoff_delay(params_.get(p_.land_dwell));
    const msg::VehicleStatus& vs = status_.peek();
    const bool landed = !land_.published() || land_.peek().landed;
    const bool airborne = vs.armed && !landed && vs.mode != msg::VehicleStatus::Mode::Idle;

    msg::MissionCommand mc;
    if (command_in_.update(mc)) {
        using R = msg::MissionCommand::Request;
        if (mc.request == R::FullMission) {
            hold_goto_ = false;
            sequencer_.start_full(now);
        } else if (mc.request == R::Abort) {
            hold_goto_ = false;
            sequencer_.abort(now);
        } else if (mc.request == R::StartPhase) {
            if (mc.phase == msg::MissionPhase::GotoPosition) {
                for (int i = 0; i < 3; ++i) goto_[i] = mc.position_m[i];
            }
            hold_goto_ = mc.phase == msg::MissionPhase::GotoPosition;
            sequencer_.start_phase(mc.phase, now, airborne);
        }
    }

    // The failsafe module's verdict comes before the phase logic: a paused or ended mission
    // commands nothing.
    if (failsafe_.published()) {
        const msg::FailsafeStatus& fs = failsafe_.peek();
        if (fs.mission_ended) {
            hold_goto_ = false;
            sequencer_.fail(now);
        } else if (fs.mission_paused) {
            sequencer_.suspend(now);
        } else {
            sequencer_.resume(now);
        }
    }

    MissionSequencer::Inputs in;
    in.now_us = now;
    in.armed = vs.armed;
    in.landed = landed;
    in.takeoff_done = vs.takeoff_done;
    in.in_takeoff = vs.mode == msg::VehicleStatus::Mode::Takeoff;
    in.in_offboard = vs.mode == msg::VehicleStatus::Mode::Offboard;
    const core::Subscription<msg::PhaseReport>* report = nullptr;
    switch (sequencer_.phase()) {
        case msg::MissionPhase::Waypoints: report = &trajectory_; break;
        case msg::MissionPhase::SonarLanding: report = &sonar_landing_; break;
        case msg::MissionPhase::TargetFollowing: report = &follower_; break;
        default: break;
    }
    if (report != nullptr && report->published()) {
        in.report_seq = report->peek().phase_seq;
        in.report_done = report->peek().done;
        in.report_failed = report->peek().failed;
    }
    in.goto_reached = position_control_.published() && position_control_.peek().goal_reached &&
                      now - position_control_.peek().timestamp_us < 500000u;

    const MissionSequencer::Outputs out = sequencer_.update(in);
    if (out.command != msg::VehicleCommand::Command::None) {
        msg::VehicleCommand cmd;
        cmd.timestamp_us = now;
        cmd.command = out.command;
        cmd.param = out.command_param;
        vehicle_command_.publish(cmd);
    }
    // `dronecourse pos` keeps the vehicle at the position once reached (phase Done), as the
    // course's position controller does, until another command.
    if (sequencer_.phase() == msg::MissionPhase::GotoPosition ||
        (hold_goto_ && sequencer_.phase() == msg::MissionPhase::Done)) {
        msg::PositionSetpoint sp;
        sp.timestamp_us = now;
        for (int i = 0; i < 3; ++i) sp.position_m[i] = goto_[i];
        setpoint_.publish(sp);
    }
    if (sequencer_.phase() != last_phase_) {
        DC_LOG_INFO("mission", "%s -> %s", msg::phase_name(last_phase_), msg::phase_name(sequencer_.phase()));
        last_phase_ = sequencer_.phase();
    }
    msg::MissionStatus st;
    st.timestamp_us = now;
    st.phase = sequencer_.phase();
    st.full_mission = sequencer_.full_mission();
    st.phase_start_us = sequencer_.phase_start_us();
    st.phase_seq = sequencer_.phase_seq();
    mission_status_.publish(st);
}

}  // namespace mission
