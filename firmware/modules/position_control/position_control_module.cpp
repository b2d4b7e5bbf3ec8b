#include "firmware/modules/position_control/position_control_module.hpp"

namespace position_control {

namespace {
constexpr core::ParamField<PositionControlModule::Params> kParams[] = {
    core::param(&PositionControlModule::Params::gain, "POS_GAIN", 0.8f, 0.f, 20.f, "1/s", "position controller P gain"),
    core::param(&PositionControlModule::Params::accept_rad, "POS_ACCEPT_RAD", 2.f, 0.05f, 50.f, "m", "goal reached within this distance"),
    core::param(&PositionControlModule::Params::max_speed, "POS_MAX_SPEED", 5.f, 0.1f, 20.f, "m/s", "speed limit of the velocity command"),
    core::param(&PositionControlModule::Params::sp_timeout, "POS_SP_TIMEOUT", 1.f, 0.05f, 10.f, "s", "a setpoint older than this is ignored"),
};
}  // namespace

PositionControlModule::PositionControlModule(const modules::ModuleContext& c)
    : setpoint_(c.topics.position_setpoint), position_(c.topics.vehicle_local_position),
      velocity_(c.topics.velocity_setpoint), status_(c.topics.position_control_status), registry_(c.params),
      clock_(c.clock) {}

bool PositionControlModule::init() { return params_.add(registry_, kParams, p_); }

void PositionControlModule::update() {
    if (params_.changed()) {
        controller_.set_gain(params_.get(p_.gain));
        controller_.set_acceptance_radius(params_.get(p_.accept_rad));
        controller_.set_max_speed(params_.get(p_.max_speed));
    }
    const uint64_t now = clock_.now_us();
    msg::PositionSetpoint sp;
    if (setpoint_.update(sp)) {
        const Eigen::Vector3f p(sp.position_m[0], sp.position_m[1], sp.position_m[2]);
        if (p.allFinite()) {
            controller_.set_setpoint(p);
            setpoint_time_us_ = now;
        }
    }
    if (!position_.published() || setpoint_time_us_ == 0) return;
    if (static_cast<float>(now - setpoint_time_us_) * 1e-6f > params_.get(p_.sp_timeout)) return;
    const msg::VehicleLocalPosition& lp = position_.peek();
    if (!lp.valid) return;
    const Eigen::Vector3f here(lp.position_m[0], lp.position_m[1], lp.position_m[2]);
    const msg::PositionSetpoint& last = setpoint_.peek();
    Eigen::Vector3f ff(last.velocity_ff_m_s[0], last.velocity_ff_m_s[1], last.velocity_ff_m_s[2]);
    if (!ff.allFinite()) ff.setZero();
    bool limited = false;
    const Eigen::Vector3f v = controller_.command(here, ff, last.max_speed_m_s, &limited);

    msg::VelocitySetpoint out;
    out.timestamp_us = now;
    for (int i = 0; i < 3; ++i) out.velocity_m_s[i] = v(i);
    // The target's acceleration passes straight on: the position loop has nothing to add to it.
    for (int i = 0; i < 3; ++i) out.accel_ff_m_s2[i] = std::isfinite(last.accel_ff_m_s2[i]) ? last.accel_ff_m_s2[i] : 0.f;
    out.yaw_rad = last.yaw_rad;
    velocity_.publish(out);

    msg::PositionControlStatus st;
    st.timestamp_us = now;
    st.distance_m = (controller_.setpoint() - here).norm();
    st.goal_reached = controller_.is_goal_reached(here);
    st.limited = limited;
    status_.publish(st);
}

}  // namespace position_control
