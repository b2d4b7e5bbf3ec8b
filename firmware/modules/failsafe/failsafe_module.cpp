#include "firmware/modules/failsafe/failsafe_module.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "firmware/core/log.hpp"

namespace failsafe {
namespace {

using P = FailsafeModule::Params;
using Action = msg::FailsafeAction;
using Condition = msg::FailsafeCondition;
using Mode = msg::VehicleStatus::Mode;
constexpr int kActMax = msg::kFailsafeActionMax;

constexpr core::ParamField<P> kParams[] = {
    // Actions: 0 none (not watched), 1 warn, 2 hold, 3 return, 4 land, 5 descend, 6 disarm.
    core::param(&P::nav_act, "FS_NAV_ACT", 5, 0, kActMax, "", "position fix lost or estimator unhealthy: action"),
    core::param(&P::nav_hold, "FS_NAV_HOLD", 1.f, 0.f, 60.f, "s", "position fix lost or estimator unhealthy: hold-off"),
    core::param(&P::sonar_act, "FS_SON_ACT", 3, 0, kActMax, "", "sonar silent during the sonar landing: action"),
    core::param(&P::sonar_hold, "FS_SON_HOLD", 1.f, 0.f, 60.f, "s", "sonar silent during the sonar landing: hold-off"),
    core::param(&P::target_act, "FS_TGT_ACT", 3, 0, kActMax, "", "truck's track lost while following: action"),
    core::param(&P::target_hold, "FS_TGT_HOLD", 0.f, 0.f, 600.f, "s", "truck's track lost while following: hold-off past FS_TGT_TMO"),
    core::param(&P::gimbal_act, "FS_GMB_ACT", 3, 0, kActMax, "", "gimbal offline while following: action"),
    core::param(&P::gimbal_hold, "FS_GMB_HOLD", 2.f, 0.f, 60.f, "s", "gimbal offline while following: hold-off"),
    core::param(&P::can_act, "FS_CAN_ACT", 1, 0, kActMax, "", "a CAN node's heartbeat lost: action"),
    core::param(&P::can_hold, "FS_CAN_HOLD", 0.f, 0.f, 60.f, "s", "a CAN node's heartbeat lost: hold-off"),
    core::param(&P::fence_act, "FS_FENCE_ACT", 3, 0, kActMax, "", "outside the geofence: action"),
    core::param(&P::fence_hold, "FS_FENCE_HOLD", 0.f, 0.f, 60.f, "s", "outside the geofence: hold-off"),
    core::param(&P::att_act, "FS_ATT_ACT", 4, 0, kActMax, "", "tilt far from its setpoint (loss of control): action"),
    core::param(&P::att_hold, "FS_ATT_HOLD", 1.f, 0.f, 60.f, "s", "tilt far from its setpoint (loss of control): hold-off"),
    core::param(&P::bat_low_act, "FS_BLOW_ACT", 3, 0, kActMax, "", "battery low (FS_BAT_LOW): action"),
    core::param(&P::bat_low_hold, "FS_BLOW_HOLD", 2.f, 0.f, 60.f, "s", "battery low: hold-off"),
    core::param(&P::bat_crit_act, "FS_BCRIT_ACT", 4, 0, kActMax, "", "battery critical (FS_BAT_CRIT): action"),
    core::param(&P::bat_crit_hold, "FS_BCRIT_HOLD", 2.f, 0.f, 60.f, "s", "battery critical: hold-off"),
    core::param(&P::mission_act, "FS_MIS_ACT", 3, 0, kActMax, "", "the mission gave up in the air: action"),
    core::param(&P::mission_hold, "FS_MIS_HOLD", 0.f, 0.f, 60.f, "s", "the mission gave up in the air: hold-off"),
    core::param(&P::fix_tmo, "FS_POS_TMO", 1.f, 0.1f, 10.f, "s", "position fix older than this is lost"),
    core::param(&P::sonar_tmo, "FS_SON_TMO", 1.f, 0.1f, 10.f, "s", "sonar silent this long is lost"),
    // Level over flat ground a sound sonar reads the same range but never the same bits (its
    // noise); a frozen one is caught at once when the vehicle climbs or sinks.
    core::param(&P::sonar_stuck, "FS_SON_STUCK", 10.f, 0.f, 600.f, "s", "sonar repeating one reading this long is lost (0 off)"),
    core::param(&P::sonar_stuck_dz, "FS_SON_STK_DZ", 0.3f, 0.05f, 10.f, "m", "... or while the height changes this much"),
    core::param(&P::target_tmo, "FS_TGT_TMO", 120.f, 1.f, 600.f, "s", "truck unseen this long while following is lost"),
    core::param(&P::fence_r, "FS_FENCE_R", 400.f, 10.f, 10000.f, "m", "geofence radius around home (horizontal)"),
    core::param(&P::fence_alt, "FS_FENCE_ALT", 100.f, 5.f, 1000.f, "m", "geofence height above home"),
    core::param(&P::att_err, "FS_ATT_ERR", 0.8f, 0.1f, 3.f, "rad", "tilt error beyond which control is lost"),
    // PX4's defaults (BAT_LOW_THR 15 %, BAT_CRIT_THR 7 %) leave less for the way back than this
    // mission's 400 m fence needs at 5 m/s against wind: 25 % and 10 % here.
    core::param(&P::bat_low, "FS_BAT_LOW", 0.25f, 0.f, 1.f, "", "battery low below this share of its energy"),
    core::param(&P::bat_crit, "FS_BAT_CRIT", 0.10f, 0.f, 1.f, "", "battery critical below this share of its energy"),
    core::param(&P::rtl_alt, "FS_RTL_ALT", 15.f, 2.f, 100.f, "m", "return: height above home to fly back at"),
    core::param(&P::rtl_speed, "FS_RTL_SPD", 5.f, 0.5f, 15.f, "m/s", "return: horizontal speed"),
    core::param(&P::descend_speed, "FS_DESC_SPD", 0.7f, 0.1f, 3.f, "m/s", "descend without position: vertical speed"),
};

// In msg::FailsafeCondition's order.
constexpr core::IntParam P::*kActs[FailsafePolicy::kCount] = {&P::nav_act, &P::sonar_act, &P::target_act,
                                                              &P::gimbal_act, &P::can_act, &P::fence_act,
                                                              &P::att_act, &P::bat_low_act, &P::bat_crit_act,
                                                              &P::mission_act};
constexpr core::FloatParam P::*kHolds[FailsafePolicy::kCount] = {&P::nav_hold, &P::sonar_hold, &P::target_hold,
                                                                 &P::gimbal_hold, &P::can_hold, &P::fence_hold,
                                                                 &P::att_hold, &P::bat_low_hold, &P::bat_crit_hold,
                                                                 &P::mission_hold};

float age_s(uint64_t now, uint64_t seen) { return seen == 0 ? -1.f : static_cast<float>(now - seen) * 1e-6f; }

Eigen::Vector3f thrust_axis(const float q[4]) {
    const Eigen::Quaternionf r = Eigen::Quaternionf(q[0], q[1], q[2], q[3]).normalized();
    return r * Eigen::Vector3f::UnitZ();
}

}  // namespace

FailsafeModule::FailsafeModule(const modules::ModuleContext& c)
    : vehicle_status_(c.topics.vehicle_status), land_(c.topics.vehicle_land_detected),
      estimator_(c.topics.estimator_status), fix_(c.topics.sensor_position_fix), sonar_(c.topics.distance_sensor),
      track_(c.topics.target_position_ned_filtered), gimbal_(c.topics.gimbal_status),
      position_(c.topics.vehicle_local_position), attitude_(c.topics.vehicle_attitude),
      attitude_sp_(c.topics.attitude_setpoint), battery_(c.topics.battery_status), mission_(c.topics.mission_status), status_(c.topics.failsafe_status),
      vehicle_command_(c.topics.vehicle_command), setpoint_(c.topics.position_setpoint), registry_(c.params),
      clock_(c.clock) {}

bool FailsafeModule::init() { return params_.add(registry_, kParams, p_); }

void FailsafeModule::configure() {
    FailsafePolicy::Config pc;
    for (int i = 0; i < FailsafePolicy::kCount; ++i) {
        pc.rules[i].action = static_cast<Action>(params_.get(p_.*kActs[i]));
        pc.rules[i].holdoff_s = params_.get(p_.*kHolds[i]);
    }
    policy_.configure(pc);
    ConditionMonitor::Config mc;
    mc.fix_timeout_s = params_.get(p_.fix_tmo);
    mc.sonar_timeout_s = params_.get(p_.sonar_tmo);
    mc.target_timeout_s = params_.get(p_.target_tmo);
    mc.fence_radius_m = params_.get(p_.fence_r);
    mc.fence_height_m = params_.get(p_.fence_alt);
    mc.tilt_error_rad = params_.get(p_.att_err);
    mc.battery_low = params_.get(p_.bat_low);
    mc.battery_critical = params_.get(p_.bat_crit);
    monitor_.configure(mc);
    FrozenReading::Config fc;
    fc.max_s = params_.get(p_.sonar_stuck);
    fc.max_climb_m = params_.get(p_.sonar_stuck_dz);
    sonar_frozen_.configure(fc);
    return_config_.height_m = params_.get(p_.rtl_alt);
    return_config_.speed_m_s = params_.get(p_.rtl_speed);
    descend_speed_ = params_.get(p_.descend_speed);
}

ConditionMonitor::Inputs FailsafeModule::sense(uint64_t now) {
    ConditionMonitor::Inputs in;
    const msg::VehicleStatus& vs = vehicle_status_.peek();
    in.airborne = vs.armed && msg::is_flight_mode(vs.mode);
    in.touching_down = land_.published() && land_.peek().maybe_landed;
    msg::SensorPositionFix fix;
    if (fix_.update(fix)) fix_seen_us_ = now;
    msg::DistanceSensor range;
    const msg::VehicleLocalPosition& lp = position_.peek();
    if (sonar_.update(range)) {
        sonar_seen_us_ = now;
        sonar_frozen_.add(range.timestamp_us, range.distance_m, range.valid, -lp.position_m[2]);
    }
    msg::AttitudeSetpoint asp;
    if (attitude_sp_.update(asp)) attitude_sp_seen_us_ = now;
    in.fix_age_s = age_s(now, fix_seen_us_);
    in.sonar_age_s = age_s(now, sonar_seen_us_);
    in.sonar_stuck = sonar_frozen_.stuck();
    // A heading not aligned yet (no compass: it aligns from the fix's velocity once the vehicle
    // moves) is not a navigation failure, nor is the fix's velocity alone refused (a jolt: seen
    // on the truck's bed with CAN frames lost); a tilt not aligned, or the fix's position
    // refused (its latest test ratio past the gate), is.
    const msg::EstimatorStatus& es = estimator_.peek();
    const bool position_refused = !es.healthy && es.yaw_aligned && es.test_ratio_position > 1.f;
    in.estimator_healthy = estimator_.published() && es.tilt_aligned && !position_refused;

    const msg::MissionStatus& ms = mission_.peek();
    in.phase = ms.phase;
    const msg::TargetPositionNedFiltered& track = track_.peek();
    if (ms.phase_seq != phase_seq_) {
        // A new phase: the truck counts as seen in it only once the track is corrected anew.
        phase_seq_ = ms.phase_seq;
        corrections_at_phase_start_ = track.corrections;
    }
    in.target_seen_this_phase = track.corrections > corrections_at_phase_start_;
    if (ms.phase != msg::MissionPhase::Failed) {
        mission_failed_seen_ = mission_gave_up_ = false;
    } else if (!mission_failed_seen_) {
        mission_failed_seen_ = true;
        mission_gave_up_ = policy_.latched() == Action::None;
    }
    in.mission_gave_up = mission_gave_up_;
    in.target_age_s = age_s(now, track.last_correction_us);
    in.gimbal_reported = gimbal_.published();
    in.gimbal_online = gimbal_.peek().online;

    if (can_ != nullptr) {
        hal::CanNodeInfo node;
        for (size_t i = 0; i < can_->node_count(); ++i) {
            if (can_->node(i, node) && !node.online) ++in.can_nodes_lost;
        }
    }

    if (vs.armed && !home_set_ && lp.valid) {
        // Home is where the vehicle was first armed: the take-off point of the mission.
        for (int i = 0; i < 3; ++i) home_[i] = lp.position_m[i];
        home_set_ = true;
    }
    in.home_set = home_set_ && lp.valid;
    in.distance_from_home_m = std::hypot(lp.position_m[0] - home_[0], lp.position_m[1] - home_[1]);
    in.height_above_home_m = home_[2] - lp.position_m[2];

    in.battery_reported = battery_.published();
    in.battery_remaining = hal::remaining_fraction(battery_.peek());

    in.attitude_setpoint_fresh = attitude_sp_seen_us_ != 0 && now - attitude_sp_seen_us_ < 500000u;
    if (in.attitude_setpoint_fresh && attitude_.published()) {
        const float c = thrust_axis(attitude_.peek().q).dot(thrust_axis(attitude_sp_.peek().q_d));
        in.tilt_error_rad = std::acos(std::fmax(-1.f, std::fmin(1.f, c)));
    }
    return in;
}

void FailsafeModule::record(uint64_t now, const FailsafePolicy::Outputs& out) {
    for (int i = 0; i < FailsafePolicy::kCount; ++i) {
        const uint16_t bit = static_cast<uint16_t>(1u << i);
        const bool triggered = (out.newly_triggered_mask & bit) != 0;
        if (!triggered && (out.cleared_mask & bit) == 0) continue;
        const auto c = static_cast<Condition>(i);
        const auto rule_action = static_cast<Action>(params_.get(p_.*kActs[i]));
        if (triggered) {
            DC_LOG_WARN("failsafe", "%s: %s", msg::failsafe_condition_name(c), msg::failsafe_action_name(rule_action));
        } else {
            DC_LOG_INFO("failsafe", "%s cleared", msg::failsafe_condition_name(c));
        }
        if (event_count_ < kMaxEvents) {
            events_[event_count_] = Event{static_cast<uint32_t>(now / 1000u), c, rule_action, !triggered};
        }
        ++event_count_;
    }
}

void FailsafeModule::command(uint64_t now, msg::VehicleCommand::Command c, float param) {
    msg::VehicleCommand cmd;
    cmd.timestamp_us = now;
    cmd.command = c;
    cmd.param = param;
    vehicle_command_.publish(cmd);
}

void FailsafeModule::act(uint64_t now, Action action, bool airborne) {
    using C = msg::VehicleCommand::Command;
    const msg::VehicleStatus& vs = vehicle_status_.peek();
    const msg::VehicleLocalPosition& lp = position_.peek();
    const Eigen::Vector3f here(lp.position_m[0], lp.position_m[1], lp.position_m[2]);
    // Without a home or a position there is no way back: land where it is instead.
    if (action == Action::Return && (!home_set_ || !lp.valid)) action = Action::Land;
    if (action != acting_) {
        DC_LOG_WARN("failsafe", "action %s -> %s", msg::failsafe_action_name(acting_), msg::failsafe_action_name(action));
        if (action == Action::Return) return_.start(here, Eigen::Vector3f(home_[0], home_[1], home_[2]), return_config_);
        acting_ = action;
    }
    // Commands are idempotent and repeated until the control module's mode shows them taken.
    switch (action) {
        case Action::None:
        case Action::Warn: break;
        case Action::Hold:
            if (airborne && vs.mode != Mode::Hold) command(now, C::Hold);
            break;
        case Action::Return: {
            const ReturnPlanner::Output r = return_.update(here);
            if (r.stage == ReturnPlanner::Stage::Land) {
                if (airborne && vs.mode != Mode::Land) command(now, C::Land);
                break;
            }
            msg::PositionSetpoint sp;
            sp.timestamp_us = now;
            for (int i = 0; i < 3; ++i) sp.position_m[i] = r.position_m(i);
            sp.max_speed_m_s = r.max_speed_m_s;
            sp.yaw_rad = NAN;  // free: nothing to point at on the way home
            setpoint_.publish(sp);
            if (airborne && vs.mode != Mode::Offboard) command(now, C::Offboard);
            break;
        }
        case Action::Land:
            if (airborne && vs.mode != Mode::Land) command(now, C::Land);
            break;
        case Action::Descend:
            if (airborne && vs.mode != Mode::Descend) command(now, C::Descend, descend_speed_);
            break;
        case Action::Disarm: {
            const bool landed = land_.published() && land_.peek().landed;
            if (vs.armed && landed) command(now, C::Disarm);
            else if (airborne && vs.mode != Mode::Land) command(now, C::Land);
            break;
        }
    }
}

void FailsafeModule::update() {
    if (params_.changed()) configure();
    const uint64_t now = clock_.now_us();
    bool raised[FailsafePolicy::kCount] = {};
    const ConditionMonitor::Inputs sensed = sense(now);
    monitor_.evaluate(sensed, raised);
    FailsafePolicy::Inputs in;
    in.now_us = now;
    for (int i = 0; i < FailsafePolicy::kCount; ++i) in.raised[i] = raised[i];
    in.armed = vehicle_status_.peek().armed;
    in.landed = !land_.published() || land_.peek().landed;
    const FailsafePolicy::Outputs out = policy_.update(in);
    record(now, out);
    act(now, out.action, sensed.airborne);
    msg::FailsafeStatus st;
    st.timestamp_us = now;
    st.raised_mask = out.raised_mask;
    st.triggered_mask = out.triggered_mask;
    st.action = acting_;
    st.mission_paused = out.mission_paused;
    st.mission_ended = out.mission_ended;
    st.triggers = policy_.triggers();
    status_.publish(st);
}

core::ConsoleCommand FailsafeModule::console_command() {
    return core::ConsoleCommand{"failsafe", "failsafe: conditions, hold-offs, actions, what was done", &FailsafeModule::run,
                                this};
}

bool FailsafeModule::run(void* context, const core::Args& args, core::Printer& out) {
    const FailsafeModule& self = *static_cast<const FailsafeModule*>(context);
    if (args.count != 1) {
        out.print("usage: failsafe\n");
        return false;
    }
    const msg::FailsafeStatus& st = self.status_.latest();
    out.printf("action %s, mission %s, %lu triggered since start\n", msg::failsafe_action_name(st.action),
               st.mission_ended ? "ended" : (st.mission_paused ? "paused" : "running"),
               static_cast<unsigned long>(st.triggers));
    out.print("condition    state      hold-off  action\n");
    for (int i = 0; i < FailsafePolicy::kCount; ++i) {
        const uint16_t bit = static_cast<uint16_t>(1u << i);
        const char* state = (st.triggered_mask & bit) != 0 ? "TRIGGERED" : ((st.raised_mask & bit) != 0 ? "pending" : "clear");
        out.printf("%-12s %-10s %6.1f s  %s\n", msg::failsafe_condition_name(static_cast<Condition>(i)), state,
                   static_cast<double>(self.params_.get(self.p_.*kHolds[i])),
                   msg::failsafe_action_name(static_cast<Action>(self.params_.get(self.p_.*kActs[i]))));
    }
    const size_t shown = self.event_count_ < kMaxEvents ? self.event_count_ : kMaxEvents;
    for (size_t k = 0; k < shown; ++k) {
        const Event& e = self.events_[k];
        out.printf("%9.2f s  %-12s %s\n", static_cast<double>(e.time_ms) * 1e-3, msg::failsafe_condition_name(e.condition),
                   e.cleared ? "cleared" : msg::failsafe_action_name(e.action));
    }
    if (self.event_count_ > shown) out.printf("(%lu more)\n", static_cast<unsigned long>(self.event_count_ - shown));
    return true;
}

}  // namespace failsafe
