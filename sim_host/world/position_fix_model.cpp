#include "sim_host/world/position_fix_model.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

PositionFixModel::PositionFixModel(const PositionFixConfig& config, Rng& rng)
    : config_(config),
      rng_(rng),
      schedule_(config.rate_hz),
      delay_us_(static_cast<uint64_t>(std::llround(std::max(0.0, config.delay_s) * 1e6))) {}

bool PositionFixModel::step(uint64_t now_us, const Vec3& position_ned, const Vec3& velocity_ned,
                            hal::PositionFixSample& out) {
    if (schedule_.due(now_us)) {
        hal::PositionFixSample fix;
        fix.timestamp_us = now_us;
        for (int i = 0; i < 3; ++i)
            fix.position_m[i] = static_cast<float>(rng_.gaussian(position_ned[i], config_.position_noise_m));
        for (int i = 0; i < 3; ++i)
            fix.velocity_m_s[i] = static_cast<float>(rng_.gaussian(velocity_ned[i], config_.velocity_noise_m_s));
        fix.position_std_m = static_cast<float>(config_.position_noise_m);
        fix.velocity_std_m_s = static_cast<float>(config_.velocity_noise_m_s);
        fix.valid = true;
        pending_.push(now_us + delay_us_, fix);
    }
    return pending_.pop_due(now_us, out);
}

}  // namespace sim
