#include "firmware/modules/control/velocity_controller.hpp"

#include <cmath>

namespace control {

namespace {
constexpr float kGravity = 9.80665f;
}

void VelocityController::configure(const Config& config) {
    config_ = config;
    Pid3::Gains g;
    g.kp = config.kp;
    g.ki = config.ki;
    g.kd = config.kd;
    g.integrator_limit = Eigen::Vector3f(3.f, 3.f, kGravity);
    g.output_limit = Eigen::Vector3f::Constant(config.max_accel_m_s2);
    pid_.set_gains(g);
}

Eigen::Vector3f VelocityController::update(const Eigen::Vector3f& velocity_setpoint, const Eigen::Vector3f& velocity,
                                           const Eigen::Vector3f& acceleration, float dt,
                                           const Eigen::Vector3f& accel_ff) {
    Eigen::Vector3f a_sp = pid_.update(velocity_setpoint - velocity, -acceleration, dt);
    if (accel_ff.allFinite()) a_sp += accel_ff.cwiseMax(-config_.max_accel_m_s2).cwiseMin(config_.max_accel_m_s2);
    const float k = config_.hover_throttle / kGravity;

    // Vertical: upward thrust between the limits (NED, so thrust z is negative).
    const float tz_unsat = k * (a_sp.z() - kGravity);
    const float tz = std::fmax(-config_.thrust_max, std::fmin(-config_.thrust_min, tz_unsat));
    Eigen::Vector3f sat_sign = Eigen::Vector3f::Zero();
    if (tz_unsat < -config_.thrust_max) sat_sign.z() = -1.f;  // wanted more upward thrust
    if (tz_unsat > -config_.thrust_min) sat_sign.z() = +1.f;

    // Horizontal: limited by the tilt and by what the thrust budget leaves.
    Eigen::Vector2f th = k * a_sp.head<2>();
    const float tilt_limit = std::fabs(tz) * std::tan(config_.max_tilt_rad);
    const float budget = std::sqrt(std::fmax(0.f, config_.thrust_max * config_.thrust_max - tz * tz));
    const float limit = std::fmin(tilt_limit, budget);
    const float norm = th.norm();
    if (norm > limit && norm > 0.f) {
        const Eigen::Vector2f cut = th * (limit / norm);
        for (int i = 0; i < 2; ++i) sat_sign(i) = th(i) > cut(i) ? 1.f : (th(i) < cut(i) ? -1.f : 0.f);
        th = cut;
    }
    // The PID's acceleration integrates in the same sign as its output; stop it where we cut.
    pid_.hold_integrator(sat_sign);
    return Eigen::Vector3f(th.x(), th.y(), tz);
}

}  // namespace control
