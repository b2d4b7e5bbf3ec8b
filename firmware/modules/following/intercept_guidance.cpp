#include "firmware/modules/following/intercept_guidance.hpp"

#include <cmath>

namespace following {

float InterceptGuidance::closing_speed(float distance_m, float target_speed_m_s) const {
    const float brakeable = std::sqrt(2.f * config_.max_accel_m_s2 * std::fmax(0.f, distance_m));
    const float left_over = std::fmax(0.f, config_.max_speed_m_s - target_speed_m_s);
    return std::fmin(brakeable, left_over);
}

InterceptGuidance::Outputs InterceptGuidance::update(const Eigen::Vector2f& vehicle,
                                                     const Eigen::Vector2f& target_position,
                                                     const Eigen::Vector2f& target_velocity, float dt) {
    Outputs out;
    const float k = std::fmax(1e-3f, config_.position_gain_1_s);
    const Eigen::Vector2f gap = target_position - vehicle;
    const float distance = gap.norm();
    if (distance <= config_.integral_radius_m) {
        integral_ += config_.integral_gain_1_s2 * dt * gap;
        const float n = integral_.norm();
        if (n > config_.integral_max_m_s) integral_ *= config_.integral_max_m_s / n;
    }
    // The correction the position controller would make on its own, held to the closing speed,
    // plus the integral's (which makes up for what the vehicle falls short by, not a closing).
    Eigen::Vector2f wanted = k * gap;
    const float allowed = closing_speed(distance, target_velocity.norm());
    if (wanted.norm() > allowed) wanted *= allowed / wanted.norm();
    wanted += integral_;
    // Its changes limited to the acceleration budget, so a new track or a jump of the estimate
    // does not tip the vehicle over (and the camera off the truck); small changes pass unchanged.
    if (correction_valid_ && dt > 0.f) {
        const Eigen::Vector2f step = wanted - correction_;
        const float max_step = config_.max_accel_m_s2 * dt;
        correction_ += step.norm() > max_step ? Eigen::Vector2f(step * (max_step / step.norm())) : step;
    } else {
        correction_ = wanted;
        correction_valid_ = true;
    }
    // As a setpoint: where the position controller's gain turns into that correction, written
    // relative to the target. Unlimited, that is the target shifted by the integral's part, so
    // the controller's newer sample of the vehicle changes its command as it should.
    out.setpoint = target_position + (correction_ - k * gap) / k;
    out.velocity_ff = target_velocity;
    out.speed_limit_m_s = config_.max_speed_m_s;
    return out;
}

}  // namespace following
