#include "firmware/modules/following/following_module.hpp"

#include <cmath>

#include "firmware/core/log.hpp"

namespace following {

namespace {
constexpr core::ParamField<FollowingModule::Params> kParams[] = {
    core::param(&FollowingModule::Params::search_h, "FOL_SEARCH_H", 12.f, 2.f, 100.f, "m", "search height above the take-off level"),
    core::param(&FollowingModule::Params::height, "FOL_HEIGHT", 6.f, 1.f, 50.f, "m", "follow height above the target"),
    core::param(&FollowingModule::Params::land_h, "FOL_LAND_H", 3.0f, 0.3f, 4.f, "m", "height above the target where the sonar takes over"),
    core::param(&FollowingModule::Params::desc_speed, "FOL_DESC_SPEED", 0.6f, 0.05f, 3.f, "m/s", "descent speed over the target"),
    core::param(&FollowingModule::Params::var_gate, "FOL_VAR_GATE", 10.f, 0.01f, 100.f, "m^2", "largest horizontal position variance followed"),
    core::param(&FollowingModule::Params::stale_time, "FOL_STALE_TIME", 2.5f, 0.2f, 30.f, "s", "track older than this is lost"),
    core::param(&FollowingModule::Params::sonar_step, "FOL_SONAR_STEP", 0.5f, 0.05f, 3.f, "m", "sonar step that means truck below"),
    core::param(&FollowingModule::Params::follow_time, "FOL_FOLLOW_TIME", 0.5f, 0.f, 60.f, "s", "inside the descent gate this long before descending"),
    core::param(&FollowingModule::Params::max_speed, "FOL_MAX_SPEED", 12.f, 0.5f, 20.f, "m/s", "the vehicle's speed limit while following"),
    core::param(&FollowingModule::Params::max_accel, "FOL_MAX_ACCEL", 3.f, 0.2f, 10.f, "m/s^2", "acceleration spent closing on the target"),
    core::param(&FollowingModule::Params::lead_time, "FOL_LEAD_TIME", 0.f, 0.f, 2.f, "s", "track predicted this far past now"),
    core::param(&FollowingModule::Params::gate_r_hi, "FOL_GATE_R_HI", 1.0f, 0.05f, 10.f, "m", "descent gate offset at the follow height"),
    core::param(&FollowingModule::Params::gate_r_lo, "FOL_GATE_R_LO", 0.35f, 0.05f, 2.f, "m", "descent gate offset in the final metre"),
    core::param(&FollowingModule::Params::gate_v_hi, "FOL_GATE_V_HI", 0.8f, 0.05f, 10.f, "m/s", "descent gate relative speed, follow height"),
    core::param(&FollowingModule::Params::gate_v_lo, "FOL_GATE_V_LO", 0.5f, 0.05f, 5.f, "m/s", "descent gate relative speed, final metre"),
    core::param(&FollowingModule::Params::int_gain, "FOL_INT_GAIN", 0.4f, 0.f, 5.f, "1/s^2", "integral gain on the offset from the target"),
    core::param(&FollowingModule::Params::var_v_gate, "FOL_VAR_V_GATE", 1.f, 0.01f, 1e4f, "m^2/s^2", "largest velocity variance an approach starts on"),
    core::param(&FollowingModule::Params::gate_var, "FOL_GATE_VAR", 0.5f, 0.001f, 100.f, "m^2", "descent gate track position variance"),
    core::param(&FollowingModule::Params::acc_ff, "FOL_ACC_FF", 1.f, 0.f, 1.f, "", "feed the track's turn acceleration forward (0 off)"),
    core::param(&FollowingModule::Params::commit_dr, "FOL_COMMIT_DR", 1.f, 0.f, 1.f, "", "committed, until landed: fly onto the bed as it was at the commit carried at its velocity (0: hold the vehicle's own velocity)"),
    core::param(&FollowingModule::Params::face, "FOL_FACE", 1.f, 0.f, 1.f, "", "yaw faces the bed off the vertical (0: yaw 0, north)"),
    core::param(&FollowingModule::Params::pursue_rng, "FOL_PURSUE_RNG", 50.f, 0.f, 80.f, "m", "searching, fly to this far from the track's prediction (0: hold)"),
    core::param(&FollowingModule::Params::pursue_time, "FOL_PURSUE_TIME", 10.f, 0.f, 60.f, "s", "searching, pursue a track corrected at most this long ago"),
    core::param(&FollowingModule::Params::face_rate, "FOL_FACE_RATE", 1.f, 0.f, 3.f, "rad/s", "fastest turn of the facing heading (0: no limit)"),
};
// Used from other tables (the position controller's gain: the intercept closes at its rate).
constexpr core::ParamUse<FollowingModule::Params> kUses[] = {core::uses(&FollowingModule::Params::pos_gain, "POS_GAIN")};
}  // namespace

FollowingModule::FollowingModule(const modules::ModuleContext& c)
    : mission_(c.topics.mission_status), target_(c.topics.target_position_ned_filtered),
      position_(c.topics.vehicle_local_position), sonar_(c.topics.distance_sensor),
      land_(c.topics.vehicle_land_detected), status_(c.topics.vehicle_status), failsafe_(c.topics.failsafe_status),
      setpoint_(c.topics.position_setpoint),
      gimbal_(c.topics.gimbal_request), command_(c.topics.vehicle_command), report_(c.topics.follower_status),
      registry_(c.params), clock_(c.clock) {}

// The guidance turns its correction into a setpoint through the position controller's gain
// (bound by name in kUses).
bool FollowingModule::init() { return params_.add(registry_, kParams, p_) && params_.use(registry_, kUses, p_); }

void FollowingModule::update() {
    const msg::MissionStatus& ms = mission_.peek();
    const bool mine = mission_.published() && ms.phase == msg::MissionPhase::TargetFollowing;
    if (!mine) {
        active_ = false;
        return;
    }
    const uint64_t now = clock_.now_us();
    if (params_.changed() || !active_) {
        FollowerLogic::Config c;
        c.search_height_m = params_.get(p_.search_h);
        c.follow_height_m = params_.get(p_.height);
        c.land_height_m = params_.get(p_.land_h);
        c.descend_speed_m_s = params_.get(p_.desc_speed);
        c.var_gate_m2 = params_.get(p_.var_gate);
        c.stale_time_s = params_.get(p_.stale_time);
        c.sonar_step_m = params_.get(p_.sonar_step);
        c.gate.dwell_s = params_.get(p_.follow_time);
        c.guidance.max_speed_m_s = params_.get(p_.max_speed);
        c.guidance.max_accel_m_s2 = params_.get(p_.max_accel);
        c.lead_time_s = params_.get(p_.lead_time);
        c.gate.radius_high_m = params_.get(p_.gate_r_hi);
        c.gate.radius_low_m = params_.get(p_.gate_r_lo);
        c.gate.speed_high_m_s = params_.get(p_.gate_v_hi);
        c.gate.speed_low_m_s = params_.get(p_.gate_v_lo);
        c.guidance.integral_gain_1_s2 = params_.get(p_.int_gain);
        c.var_velocity_gate_m2_s2 = params_.get(p_.var_v_gate);
        c.gate.var_max_m2 = params_.get(p_.gate_var);
        c.accel_feed_forward = params_.get(p_.acc_ff) != 0;
        c.commit_dead_reckoning = params_.get(p_.commit_dr) != 0;
        c.face_target = params_.get(p_.face) != 0;
        c.face_rate_rad_s = params_.get(p_.face_rate);
        c.pursue_range_m = params_.get(p_.pursue_rng);
        c.pursue_time_s = params_.get(p_.pursue_time);
        c.gate.height_high_m = c.follow_height_m;
        c.gate.height_low_m = c.final_height_m;
        c.guidance.position_gain_1_s = params_.get(p_.pos_gain);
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
    in.target.confirmed = in.target.initialised && t.confirmed;
    const msg::DistanceSensor& ds = sonar_.peek();
    // A sonar reading older than half a second is no reading.
    in.sonar_valid = sonar_.published() && ds.valid && now - ds.timestamp_us < 500000u;
    in.sonar_distance_m = ds.distance_m;
    in.landed = land_.published() && land_.peek().landed;
    in.armed = status_.published() && status_.peek().armed;
    constexpr uint16_t kNavigation = 1u << static_cast<int>(msg::FailsafeCondition::Navigation);
    in.navigation_ok = !failsafe_.published() || (failsafe_.peek().raised_mask & kNavigation) == 0;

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
        sp.yaw_rad = out.yaw_free ? NAN : out.yaw_rad;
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
