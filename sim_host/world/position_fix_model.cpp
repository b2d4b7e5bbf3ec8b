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
        const PositionFixFaults& faults = config_.faults;
        const double noise_scale = faults.degraded.active_us(now_us) ? faults.degraded_factor : 1.0;
        Vec3 measured_ned = position_ned;
        if (faults.jump.active_us(now_us)) measured_ned += Vec3(faults.jump_north_m, faults.jump_east_m, 0.0);
        hal::PositionFixSample fix;
        fix.timestamp_us = now_us;
        for (int i = 0; i < 3; ++i)
            fix.position_m[i] = static_cast<float>(rng_.gaussian(measured_ned[i], config_.position_noise_m * noise_scale));
        for (int i = 0; i < 3; ++i)
            fix.velocity_m_s[i] = static_cast<float>(rng_.gaussian(velocity_ned[i], config_.velocity_noise_m_s * noise_scale));
        fix.position_std_m = static_cast<float>(config_.position_noise_m);
        fix.velocity_std_m_s = static_cast<float>(config_.velocity_noise_m_s);
        fix.valid = true;
        pending_.push(now_us + delay_us_, fix);
    }
    hal::PositionFixSample due;
    if (!pending_.pop_due(now_us, due)) return false;
    if (config_.faults.lost.active_us(now_us)) {
        ++lost_;
        return false;
    }
    out = due;
    return true;
}

}  // namespace sim
