#include "firmware/modules/following/target_follower.hpp"

#include "firmware/core/log.hpp"

namespace following {

namespace {
const core::ParamDef kParams[] = {
    {"FOL_SEARCH_H", core::ParamType::Float, 12.f, 2.f, 100.f, "m", "search height above the take-off level"},
    {"FOL_HEIGHT", core::ParamType::Float, 6.f, 1.f, 50.f, "m", "follow height above the target"},
    {"FOL_LAND_H", core::ParamType::Float, 3.0f, 0.3f, 4.f, "m", "height above the target where the sonar takes over"},
    {"FOL_DESC_SPEED", core::ParamType::Float, 0.6f, 0.05f, 3.f, "m/s", "descent speed over the target"},
    {"FOL_VAR_GATE", core::ParamType::Float, 10.f, 0.01f, 100.f, "m^2", "largest horizontal position variance followed"},
    {"FOL_STALE_TIME", core::ParamType::Float, 2.5f, 0.2f, 30.f, "s", "track older than this is lost"},
    {"FOL_SONAR_STEP", core::ParamType::Float, 0.5f, 0.05f, 3.f, "m", "sonar step that means truck below"},
    {"FOL_FOLLOW_TIME", core::ParamType::Float, 3.f, 0.f, 60.f, "s", "steady following before descending"},
    {"FOL_MAX_SPEED", core::ParamType::Float, 8.f, 0.5f, 20.f, "m/s", "speed limit while following"},
};
}  // namespace

TargetFollower::TargetFollower(const Topics& t, core::ParamRegistry& params, const hal::Clock& clock)
    : mission_(t.mission), target_(t.target), position_(t.position), sonar_(t.sonar), land_(t.land_detected),
      status_(t.status), setpoint_(t.setpoint), gimbal_(t.gimbal), command_(t.command), report_(t.report),
      registry_(params), clock_(clock) {}

bool TargetFollower::init() { return table_.add(registry_, kParams, handles_); }

void TargetFollower::update() {
    const msg::MissionStatus& ms = mission_.peek();
    const bool mine = mission_.published() && ms.phase == msg::MissionPhase::TargetFollowing;
    if (!mine) {
        active_ = false;
        return;
    }
    const uint64_t now = clock_.now_us();
    if (table_.changed() || !active_) {
        FollowerLogic::Config c;
        c.search_height_m = table_.f(handles_[0]);
        c.follow_height_m = table_.f(handles_[1]);
        c.land_height_m = table_.f(handles_[2]);
        c.descend_speed_m_s = table_.f(handles_[3]);
        c.var_gate_m2 = table_.f(handles_[4]);
        c.stale_time_s = table_.f(handles_[5]);
        c.sonar_step_m = table_.f(handles_[6]);
        c.follow_time_s = table_.f(handles_[7]);
        c.max_speed_m_s = table_.f(handles_[8]);
        logic_.configure(c);
    }
    if (!active_ || ms.phase_seq != active_seq_) {
        logic_.start(now);
        active_ = true;
        active_seq_ = ms.phase_seq;
        gimbal_sent_ = false;
    }

    FollowerLogic::Inputs in;
    in.now_us = now;
    const msg::VehicleLocalPosition& lp = position_.peek();
    in.position = Eigen::Vector3f(lp.position_m[0], lp.position_m[1], lp.position_m[2]);
    const msg::TargetPositionNedFiltered& t = target_.peek();
    in.target.position = Eigen::Vector3f(t.position_m[0], t.position_m[1], t.position_m[2]);
    in.target.velocity = Eigen::Vector3f(t.velocity_m_s[0], t.velocity_m_s[1], t.velocity_m_s[2]);
    in.target.var_position = Eigen::Vector3f(t.var_position_m2[0], t.var_position_m2[1], t.var_position_m2[2]);
    in.target.last_correction_us = t.last_correction_us;
    in.target.initialised = target_.published() && t.initialised;
    const msg::DistanceSensor& ds = sonar_.peek();
    // A sonar reading older than half a second is no reading.
    in.sonar_valid = sonar_.published() && ds.valid && now - ds.timestamp_us < 500000u;
    in.sonar_distance_m = ds.current_distance_m;
    in.landed = land_.published() && land_.peek().landed;
    in.armed = status_.published() && status_.peek().armed;

    const FollowerLogic::State before = logic_.state();
    const FollowerLogic::Outputs out = logic_.update(in);
    if (logic_.state() != before) {
        DC_LOG_INFO("following", "%s -> %s", FollowerLogic::state_name(before), FollowerLogic::state_name(logic_.state()));
    }

    using C = msg::VehicleCommand::Command;
    msg::VehicleCommand cmd;
    cmd.timestamp_us = now;
    if (out.request_disarm) {
        if (in.armed) {
            cmd.command = C::Disarm;
            command_.publish(cmd);
        }
    } else if (logic_.state() != FollowerLogic::State::Done) {
        if (in.armed && status_.peek().mode != msg::VehicleStatus::Mode::Offboard) {
            cmd.command = C::Offboard;
            command_.publish(cmd);
        }
        msg::PositionSetpoint sp;
        sp.timestamp_us = now;
        for (int i = 0; i < 3; ++i) {
            sp.position_m[i] = out.setpoint(i);
            sp.velocity_ff_m_s[i] = out.velocity_ff(i);
        }
        sp.max_speed_m_s = out.speed_limit_m_s;
        setpoint_.publish(sp);
    }

    // The gimbal: the sweep angles each run while searching, the switch to automatic once.
    if (!out.gimbal_automatic || !last_gimbal_auto_ || !gimbal_sent_) {
        msg::GimbalRequest g;
        g.timestamp_us = now;
        g.automatic = out.gimbal_automatic;
        g.pitch_rad = out.gimbal_pitch_rad;
        g.yaw_rad = out.gimbal_yaw_rad;
        gimbal_.publish(g);
        gimbal_sent_ = true;
    }
    last_gimbal_auto_ = out.gimbal_automatic;

    msg::PhaseReport r;
    r.timestamp_us = now;
    r.phase = msg::MissionPhase::TargetFollowing;
    r.phase_seq = active_seq_;
    r.state = static_cast<uint8_t>(logic_.state());
    r.state_name = FollowerLogic::state_name(logic_.state());
    r.progress[0] = logic_.height_above_target();
    r.progress[1] = static_cast<float>(logic_.aborts());
    r.done = logic_.state() == FollowerLogic::State::Done;
    report_.publish(r);
}

}  // namespace following
