#include "firmware/modules/control/control_module.hpp"

#include <cmath>

#include "firmware/core/log.hpp"

namespace control {

namespace {
constexpr core::ParamField<ControlModule::Params> kParams[] = {
    core::param(&ControlModule::Params::hover_thr, "MPC_HOVER_THR", 0.5f, 0.1f, 0.9f, "", "collective thrust that hovers"),
    core::param(&ControlModule::Params::velxy_p, "MPC_VELXY_P", 1.8f, 0.f, 10.f, "1/s", "horizontal velocity P"),
    core::param(&ControlModule::Params::velxy_i, "MPC_VELXY_I", 0.4f, 0.f, 10.f, "1/s^2", "horizontal velocity I"),
    core::param(&ControlModule::Params::velxy_d, "MPC_VELXY_D", 0.2f, 0.f, 2.f, "", "horizontal velocity D"),
    core::param(&ControlModule::Params::velz_p, "MPC_VELZ_P", 4.f, 0.f, 20.f, "1/s", "vertical velocity P"),
    core::param(&ControlModule::Params::velz_i, "MPC_VELZ_I", 2.f, 0.f, 20.f, "1/s^2", "vertical velocity I"),
    core::param(&ControlModule::Params::tiltmax, "MPC_TILTMAX", 0.6f, 0.05f, 1.4f, "rad", "largest tilt the velocity loop asks for"),
    core::param(&ControlModule::Params::thr_min, "MPC_THR_MIN", 0.08f, 0.f, 0.5f, "", "lowest collective thrust in flight"),
    core::param(&ControlModule::Params::thr_max, "MPC_THR_MAX", 0.9f, 0.5f, 1.f, "", "highest collective thrust"),
    core::param(&ControlModule::Params::hold_p, "MPC_HOLD_P", 1.0f, 0.f, 10.f, "1/s", "position hold gain (hold, takeoff, land)"),
    core::param(&ControlModule::Params::tko_speed, "MPC_TKO_SPEED", 1.5f, 0.2f, 5.f, "m/s", "take-off climb speed"),
    core::param(&ControlModule::Params::land_speed, "MPC_LAND_SPEED", 0.7f, 0.1f, 3.f, "m/s", "landing descent speed"),
    core::param(&ControlModule::Params::sp_timeout, "MPC_SP_TIMEOUT", 0.5f, 0.05f, 5.f, "s", "offboard setpoint age that falls back to hold"),
    core::param(&ControlModule::Params::roll_p, "MC_ROLL_P", 6.5f, 0.f, 20.f, "1/s", "roll angle P"),
    core::param(&ControlModule::Params::pitch_p, "MC_PITCH_P", 6.5f, 0.f, 20.f, "1/s", "pitch angle P"),
    core::param(&ControlModule::Params::yaw_p, "MC_YAW_P", 2.0f, 0.f, 10.f, "1/s", "yaw angle P"),
    core::param(&ControlModule::Params::rr_p, "MC_RR_P", 0.15f, 0.f, 2.f, "", "roll rate P"),
    core::param(&ControlModule::Params::rr_i, "MC_RR_I", 0.2f, 0.f, 2.f, "", "roll rate I"),
    core::param(&ControlModule::Params::rr_d, "MC_RR_D", 0.003f, 0.f, 0.1f, "", "roll rate D"),
    core::param(&ControlModule::Params::pr_p, "MC_PR_P", 0.15f, 0.f, 2.f, "", "pitch rate P"),
    core::param(&ControlModule::Params::pr_i, "MC_PR_I", 0.2f, 0.f, 2.f, "", "pitch rate I"),
    core::param(&ControlModule::Params::pr_d, "MC_PR_D", 0.003f, 0.f, 0.1f, "", "pitch rate D"),
    core::param(&ControlModule::Params::yr_p, "MC_YR_P", 1.0f, 0.f, 5.f, "", "yaw rate P"),
    core::param(&ControlModule::Params::yr_i, "MC_YR_I", 0.1f, 0.f, 5.f, "", "yaw rate I"),
    core::param(&ControlModule::Params::idle_thr, "MC_IDLE_THR", 0.05f, 0.f, 0.3f, "", "motor throttle when armed on the ground"),
};
}  // namespace

ControlModule::ControlModule(const modules::ModuleContext& c)
    : command_(c.topics.vehicle_command), velocity_sp_(c.topics.velocity_setpoint),
      local_position_(c.topics.vehicle_local_position), attitude_(c.topics.vehicle_attitude),
      land_(c.topics.vehicle_land_detected), range_(c.topics.distance_sensor), status_(c.topics.vehicle_status),
      attitude_sp_out_(c.topics.attitude_setpoint), rates_sp_out_(c.topics.rates_setpoint),
      controls_out_(c.topics.actuator_controls), outputs_out_(c.topics.actuator_outputs), registry_(c.params),
      clock_(c.clock) {}

bool ControlModule::init() {
    if (!params_.add(registry_, kParams, p_)) return false;
    refresh_params();
    return true;
}

void ControlModule::refresh_params() {
    if (!params_.changed()) return;
    VelocityController::Config vc;
    vc.kp = Eigen::Vector3f(params_.get(p_.velxy_p), params_.get(p_.velxy_p), params_.get(p_.velz_p));
    vc.ki = Eigen::Vector3f(params_.get(p_.velxy_i), params_.get(p_.velxy_i), params_.get(p_.velz_i));
    vc.kd = Eigen::Vector3f(params_.get(p_.velxy_d), params_.get(p_.velxy_d), 0.f);
    vc.hover_throttle = params_.get(p_.hover_thr);
    vc.thrust_min = params_.get(p_.thr_min);
    vc.thrust_max = params_.get(p_.thr_max);
    vc.max_tilt_rad = params_.get(p_.tiltmax);
    velocity_.configure(vc);
    attitude_ctrl_.set_gains(Eigen::Vector3f(params_.get(p_.roll_p), params_.get(p_.pitch_p), params_.get(p_.yaw_p)));
    RateController::Config rc;
    rc.kp = Eigen::Vector3f(params_.get(p_.rr_p), params_.get(p_.pr_p), params_.get(p_.yr_p));
    rc.ki = Eigen::Vector3f(params_.get(p_.rr_i), params_.get(p_.pr_i), params_.get(p_.yr_i));
    rc.kd = Eigen::Vector3f(params_.get(p_.rr_d), params_.get(p_.pr_d), 0.f);
    rate_.configure(rc);
    hover_ = params_.get(p_.hover_thr);
    hold_gain_ = params_.get(p_.hold_p);
    takeoff_speed_ = params_.get(p_.tko_speed);
    land_speed_ = params_.get(p_.land_speed);
    sp_timeout_ = params_.get(p_.sp_timeout);
    idle_ = params_.get(p_.idle_thr);
}

bool ControlModule::airborne() const { return msg::is_flight_mode(mode_); }

void ControlModule::enter(Mode m) {
    if (m == Mode::Hold || m == Mode::Land) {
        hold_ = position_;
        hold_yaw_ = yaw_;
    }
    if (m == Mode::Disarmed || m == Mode::Idle) {
        velocity_.reset();
        rate_.reset();
    }
    if (m != mode_) DC_LOG_INFO("control", "mode %s -> %s", msg::mode_name(mode_), msg::mode_name(m));
    mode_ = m;
}

void ControlModule::handle(const msg::VehicleCommand& cmd) {
    using C = msg::VehicleCommand::Command;
    const bool landed = !land_.published() || land_.peek().landed;
    bool ok = true;
    switch (cmd.command) {
        case C::None: break;
        case C::Arm:
            if (mode_ == Mode::Disarmed && landed) enter(Mode::Idle);
            else ok = mode_ == Mode::Idle;
            break;
        case C::Disarm:
            if (mode_ == Mode::Idle || mode_ == Mode::Disarmed || (landed && mode_ != Mode::Takeoff)) enter(Mode::Disarmed);
            else ok = false;
            break;
        case C::Takeoff:
            if (!(cmd.param > 0.f) || !std::isfinite(cmd.param)) {
                ok = false;
            } else if (mode_ == Mode::Takeoff) {
                // Already climbing: nothing to do (the mission repeats commands until it sees them).
            } else {
                takeoff_height_ = cmd.param;
                hold_ = Eigen::Vector3f(position_.x(), position_.y(), position_.z() - cmd.param);
                hold_yaw_ = yaw_;
                takeoff_done_ = false;
                velocity_.reset();
                mode_ = Mode::Takeoff;
                DC_LOG_INFO("control", "takeoff to %.1f m", static_cast<double>(cmd.param));
            }
            break;
        case C::Hold:
            if (airborne()) {
                if (mode_ != Mode::Hold) enter(Mode::Hold);
            } else ok = false;
            break;
        case C::Land:
            if (airborne()) {
                if (mode_ != Mode::Land) enter(Mode::Land);
            } else ok = mode_ == Mode::Disarmed || mode_ == Mode::Idle;  // already down
            break;
        case C::Offboard:
            if (airborne()) {
                if (mode_ != Mode::Offboard) enter(Mode::Offboard);
            } else ok = false;
            break;
        case C::Descend:
            if (!(cmd.param > 0.f) || !std::isfinite(cmd.param)) {
                ok = false;
            } else if (airborne()) {
                descend_speed_ = cmd.param;
                if (mode_ != Mode::Descend) enter(Mode::Descend);
            } else ok = mode_ == Mode::Disarmed || mode_ == Mode::Idle;  // already down
            break;
    }
    if (!ok) {
        ++rejected_;
        DC_LOG_WARN("control", "command %s refused in mode %s", msg::command_name(cmd.command), msg::mode_name(mode_));
    }
}

Eigen::Vector3f ControlModule::hold_velocity(const Eigen::Vector3f& target) const {
    Eigen::Vector3f v = hold_gain_ * (target - position_);
    const float n = v.norm();
    if (n > 3.f) v *= 3.f / n;
    return v;
}

void ControlModule::update() {
    refresh_params();
    const uint64_t now = clock_.now_us();
    const float dt = 1.f / kRateHz;

    const msg::VehicleLocalPosition& lp = local_position_.peek();
    const msg::VehicleAttitude& att = attitude_.peek();
    position_ = Eigen::Vector3f(lp.position_m[0], lp.position_m[1], lp.position_m[2]);
    velocity_est_ = Eigen::Vector3f(lp.velocity_m_s[0], lp.velocity_m_s[1], lp.velocity_m_s[2]);
    const Eigen::Vector3f acceleration(lp.acceleration_m_s2[0], lp.acceleration_m_s2[1], lp.acceleration_m_s2[2]);
    const Eigen::Quaternionf q = Eigen::Quaternionf(att.q[0], att.q[1], att.q[2], att.q[3]).normalized();
    const Eigen::Vector3f rates(att.rates_rad_s[0], att.rates_rad_s[1], att.rates_rad_s[2]);
    yaw_ = yaw_of(q);
    const bool estimate_ok = local_position_.published() && attitude_.published() && lp.valid;

    msg::VehicleCommand cmd;
    if (command_.update(cmd)) handle(cmd);

    msg::VelocitySetpoint vsp;
    if (velocity_sp_.update(vsp)) velocity_sp_time_us_ = now;
    msg::DistanceSensor range;
    if (range_.update(range)) range_rate_.update(range.timestamp_us, range.distance_m, range.valid);
    // The velocity the loop closes on: the estimate's, but in Descend the sonar's sink rate
    // where it sees the ground (the estimate may be led astray by the fix that caused it).
    Eigen::Vector3f velocity_measured = velocity_est_;

    // Flying without an estimate is not possible: land in place as well as we can (hold the
    // last setpoint, descend slowly) until it returns.
    Eigen::Vector3f v_sp = Eigen::Vector3f::Zero();
    Eigen::Vector3f accel_ff = Eigen::Vector3f::Zero();  // only an offboard setpoint brings one
    float yaw_sp = hold_yaw_;
    switch (mode_) {
        case Mode::Disarmed:
        case Mode::Idle:
            break;
        case Mode::Takeoff: {
            v_sp = hold_velocity(Eigen::Vector3f(hold_.x(), hold_.y(), position_.z()));
            v_sp.z() = std::fmax(-takeoff_speed_, std::fmin(takeoff_speed_, hold_gain_ * (hold_.z() - position_.z())));
            if (std::fabs(position_.z() - hold_.z()) < 0.3f) {
                takeoff_done_ = true;
                const Eigen::Vector3f target = hold_;
                enter(Mode::Hold);
                hold_ = target;
            }
            break;
        }
        case Mode::Hold:
            v_sp = hold_velocity(hold_);
            break;
        case Mode::Offboard: {
            const bool fresh = velocity_sp_time_us_ != 0 &&
                               static_cast<float>(now - velocity_sp_time_us_) * 1e-6f <= sp_timeout_;
            const msg::VelocitySetpoint& last = velocity_sp_.peek();
            const Eigen::Vector3f v(last.velocity_m_s[0], last.velocity_m_s[1], last.velocity_m_s[2]);
            if (!fresh || !v.allFinite()) {
                DC_LOG_WARN("control", "offboard setpoint lost: hold");
                enter(Mode::Hold);
                v_sp = hold_velocity(hold_);
            } else {
                v_sp = v;
                accel_ff = Eigen::Vector3f(last.accel_ff_m_s2[0], last.accel_ff_m_s2[1], last.accel_ff_m_s2[2]);
                // NaN leaves the yaw free: the setpoint is where the vehicle points now, so
                // nothing fights what turns it (a truck's bed in a bend, under a landed vehicle).
                yaw_sp = std::isfinite(last.yaw_rad) ? last.yaw_rad : yaw_;
            }
            break;
        }
        case Mode::Land:
            v_sp = hold_velocity(Eigen::Vector3f(hold_.x(), hold_.y(), position_.z()));
            v_sp.z() = land_speed_;
            if (land_.published() && land_.peek().landed) enter(Mode::Disarmed);
            break;
        case Mode::Descend:
            // No position to trust: the horizontal setpoint is the velocity estimate itself, so
            // the velocity loop asks for no tilt (level, drifting with whatever it moves with),
            // and only the vertical speed is controlled.
            v_sp = Eigen::Vector3f(velocity_est_.x(), velocity_est_.y(), descend_speed_);
            if (range_rate_.fresh(now)) velocity_measured.z() = -range_rate_.rate_m_s();
            if (land_.published() && land_.peek().landed) enter(Mode::Disarmed);
            break;
    }
    if (!estimate_ok && airborne()) v_sp = Eigen::Vector3f(0.f, 0.f, 0.5f * land_speed_);

    msg::ActuatorOutputs out;
    out.timestamp_us = now;
    msg::ActuatorControls ctl;
    ctl.timestamp_us = now;
    msg::AttitudeSetpoint asp;
    asp.timestamp_us = now;
    msg::RatesSetpoint rsp;
    rsp.timestamp_us = now;

    if (airborne()) {
        const Eigen::Vector3f thrust = velocity_.update(v_sp, velocity_measured, acceleration, dt, accel_ff);
        const Eigen::Quaternionf q_sp = attitude_from_thrust(thrust, yaw_sp);
        Eigen::Vector3f rates_sp = attitude_ctrl_.update(q, q_sp);
        // Standing on something (the land detector's maybe-landed): what the vehicle stands on
        // holds its attitude and may turn it (a truck's bed in a bend), so the yaw rate is not
        // resisted and the rate integrators do not wind up against the surface. Fighting it,
        // they drove one motor to zero and the others up until the vehicle lifted off the bed.
        if (land_.published() && land_.peek().maybe_landed) {
            rates_sp.z() = rates.z();
            rate_.reset();
        }
        rate_derivative_ += 0.3f * ((rates - last_rates_) / dt - rate_derivative_);
        last_rates_ = rates;
        const Eigen::Vector3f torque = rate_.update(rates_sp, rates, rate_derivative_, dt);
        // Only the part of the thrust vector along the body z axis lifts the vehicle.
        const float collective = std::fmax(0.f, thrust.dot(-(q * Eigen::Vector3f::UnitZ())));
        const QuadXMixer::Result mix = mixer_.mix(torque, collective);
        if (mix.saturated) {
            // Tell the rate integrator which way the mixer cut, so it does not wind up.
            const Eigen::Vector4f achieved = mixer_.unmix(mix.throttle);
            Eigen::Vector3f sign = Eigen::Vector3f::Zero();
            for (int i = 0; i < 3; ++i) {
                const float d = torque(i) - achieved(i);
                sign(i) = d > 1e-4f ? 1.f : (d < -1e-4f ? -1.f : 0.f);
            }
            rate_.hold_integrator(sign);
        }
        for (int i = 0; i < 4; ++i) out.throttle[i] = mix.throttle(i);
        out.saturated = mix.saturated;
        for (int i = 0; i < 3; ++i) {
            ctl.torque[i] = torque(i);
            rsp.rates_rad_s[i] = rates_sp(i);
        }
        ctl.thrust = collective;
        rsp.thrust = collective;
        asp.q_d[0] = q_sp.w();
        asp.q_d[1] = q_sp.x();
        asp.q_d[2] = q_sp.y();
        asp.q_d[3] = q_sp.z();
        asp.thrust = thrust.norm();
    } else if (mode_ == Mode::Idle) {
        for (int i = 0; i < 4; ++i) out.throttle[i] = idle_;
        ctl.thrust = idle_;
    }
    out.armed = mode_ != Mode::Disarmed;

    msg::VehicleStatus st;
    st.timestamp_us = now;
    st.mode = mode_;
    st.armed = out.armed;
    st.takeoff_done = takeoff_done_;
    st.commands_rejected = rejected_;
    status_.publish(st);
    controls_out_.publish(ctl);
    outputs_out_.publish(out);
    if (airborne()) {
        attitude_sp_out_.publish(asp);
        rates_sp_out_.publish(rsp);
    }
}

}  // namespace control
