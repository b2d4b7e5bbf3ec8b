#include "firmware/modules/following/target_follower.hpp"

#include <cmath>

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
    {"FOL_FOLLOW_TIME", core::ParamType::Float, 0.5f, 0.f, 60.f, "s", "inside the descent gate this long before descending"},
    {"FOL_MAX_SPEED", core::ParamType::Float, 12.f, 0.5f, 20.f, "m/s", "the vehicle's speed limit while following"},
    {"FOL_MAX_ACCEL", core::ParamType::Float, 3.f, 0.2f, 10.f, "m/s^2", "acceleration spent closing on the target"},
    {"FOL_LEAD_TIME", core::ParamType::Float, 0.f, 0.f, 2.f, "s", "track predicted this far past now"},
    {"FOL_GATE_R_HI", core::ParamType::Float, 1.0f, 0.05f, 10.f, "m", "descent gate offset at the follow height"},
    {"FOL_GATE_R_LO", core::ParamType::Float, 0.35f, 0.05f, 2.f, "m", "descent gate offset in the final metre"},
    {"FOL_GATE_V_HI", core::ParamType::Float, 0.8f, 0.05f, 10.f, "m/s", "descent gate relative speed, follow height"},
    {"FOL_GATE_V_LO", core::ParamType::Float, 0.5f, 0.05f, 5.f, "m/s", "descent gate relative speed, final metre"},
    {"FOL_INT_GAIN", core::ParamType::Float, 0.4f, 0.f, 5.f, "1/s^2", "integral gain on the offset from the target"},
    {"FOL_VAR_V_GATE", core::ParamType::Float, 1.f, 0.01f, 1e4f, "m^2/s^2", "largest velocity variance an approach starts on"},
    {"FOL_GATE_VAR", core::ParamType::Float, 0.5f, 0.001f, 100.f, "m^2", "descent gate track position variance"},
    {"FOL_ACC_FF", core::ParamType::Int32, 1.f, 0.f, 1.f, "", "feed the track's turn acceleration forward (0 off)"},
};
}  // namespace

TargetFollower::TargetFollower(const Topics& t, core::ParamRegistry& params, const hal::Clock& clock)
    : mission_(t.mission), target_(t.target), position_(t.position), sonar_(t.sonar), land_(t.land_detected),
      status_(t.status), setpoint_(t.setpoint), gimbal_(t.gimbal), command_(t.command), report_(t.report),
      registry_(params), clock_(clock) {}

bool TargetFollower::init() {
    if (!table_.add(registry_, kParams, handles_)) return false;
    // The guidance turns its correction into a setpoint through the position controller's gain.
    position_gain_ = registry_.find("POS_GAIN");
    return true;
}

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
        c.gate.dwell_s = table_.f(handles_[7]);
        c.guidance.max_speed_m_s = table_.f(handles_[8]);
        c.guidance.max_accel_m_s2 = table_.f(handles_[9]);
        c.lead_time_s = table_.f(handles_[10]);
        c.gate.radius_high_m = table_.f(handles_[11]);
        c.gate.radius_low_m = table_.f(handles_[12]);
        c.gate.speed_high_m_s = table_.f(handles_[13]);
        c.gate.speed_low_m_s = table_.f(handles_[14]);
        c.guidance.integral_gain_1_s2 = table_.f(handles_[15]);
        c.var_velocity_gate_m2_s2 = table_.f(handles_[16]);
        c.gate.var_max_m2 = table_.f(handles_[17]);
        c.accel_feed_forward = table_.i(handles_[18]) != 0;
        c.gate.height_high_m = c.follow_height_m;
        c.gate.height_low_m = c.final_height_m;
        if (position_gain_.valid()) c.guidance.position_gain_1_s = registry_.get_float(position_gain_);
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
    in.velocity = Eigen::Vector3f(lp.velocity_m_s[0], lp.velocity_m_s[1], lp.velocity_m_s[2]);
    const msg::TargetPositionNedFiltered& t = target_.peek();
    tracking::TrackState& tr = in.target.track;
    tr.position = Eigen::Vector3f(t.position_m[0], t.position_m[1], t.position_m[2]);
    tr.velocity = Eigen::Vector3f(t.velocity_m_s[0], t.velocity_m_s[1], t.velocity_m_s[2]);
    tr.var_position = Eigen::Vector3f(t.var_position_m2[0], t.var_position_m2[1], t.var_position_m2[2]);
    tr.var_velocity = Eigen::Vector3f(t.var_velocity_m2_s2[0], t.var_velocity_m2_s2[1], t.var_velocity_m2_s2[2]);
    tr.cov_position_velocity = Eigen::Vector3f(t.cov_pos_vel_m2_s[0], t.cov_pos_vel_m2_s[1], t.cov_pos_vel_m2_s[2]);
    tr.sigma_position = Eigen::Vector3f(t.sigma_pos[0], t.sigma_pos[1], t.sigma_pos[2]);
    tr.sigma_velocity = Eigen::Vector3f(t.sigma_vel[0], t.sigma_vel[1], t.sigma_vel[2]);
    tr.turn_rate = t.turn_rate_rad_s;
    tr.var_turn_rate = t.var_turn_rate;
    in.target.timestamp_us = t.timestamp_us != 0 ? t.timestamp_us : now;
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
            sp.accel_ff_m_s2[i] = out.accel_ff(i);
        }
        sp.max_speed_m_s = out.speed_limit_m_s;
        sp.yaw_rad = out.yaw_free ? NAN : 0.f;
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
    r.progress[kProgressHeight] = logic_.height_above_target();
    r.progress[kProgressAborts] = static_cast<float>(logic_.aborts());
    r.done = logic_.state() == FollowerLogic::State::Done;
    report_.publish(r);
}

}  // namespace following
