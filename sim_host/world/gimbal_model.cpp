#include "sim_host/world/gimbal_model.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

namespace {
double approach(double value, double target, double max_step) {
    return value + std::clamp(target - value, -max_step, max_step);
}
}  // namespace

GimbalModel::GimbalModel(const GimbalConfig& config) : config_(config) {
    pitch_ = cmd_pitch_ = std::clamp(config_.initial_pitch_rad, config_.pitch_min_rad, config_.pitch_max_rad);
    yaw_ = cmd_yaw_ = std::clamp(config_.initial_yaw_rad, -config_.yaw_limit_rad, config_.yaw_limit_rad);
}

void GimbalModel::command(double pitch_rad, double yaw_rad) {
    if (std::isnan(pitch_rad) || std::isnan(yaw_rad)) {
        ++rejected_;
        return;
    }
    cmd_pitch_ = std::clamp(pitch_rad, config_.pitch_min_rad, config_.pitch_max_rad);
    cmd_yaw_ = std::clamp(yaw_rad, -config_.yaw_limit_rad, config_.yaw_limit_rad);
}

void GimbalModel::step(double dt, double t_s) {
    if (config_.stuck.active(t_s) || config_.offline.active(t_s)) return;
    const double max_step = config_.rate_rad_s * dt;
    pitch_ = approach(pitch_, cmd_pitch_, max_step);
    yaw_ = approach(yaw_, cmd_yaw_, max_step);
}

hal::GimbalStatus GimbalModel::status(uint64_t now_us) const {
    hal::GimbalStatus s;
    s.timestamp_us = now_us;
    s.pitch_rad = static_cast<float>(pitch_);
    s.yaw_rad = static_cast<float>(yaw_);
    s.online = !config_.offline.active_us(now_us);
    return s;
}

}  // namespace sim
