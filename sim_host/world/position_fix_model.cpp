#include "sim_host/world/position_fix_model.hpp"

namespace sim {

bool PositionFixModel::step(uint64_t now_us, const Vec3& position_ned, const Vec3& velocity_ned,
                            hal::PositionFixSample& out) {
    if (!schedule_.due(now_us)) return false;
    out.timestamp_us = now_us;
    for (int i = 0; i < 3; ++i)
        out.position_m[i] = static_cast<float>(rng_.gaussian(position_ned[i], config_.position_noise_m));
    for (int i = 0; i < 3; ++i)
        out.velocity_m_s[i] =
            static_cast<float>(rng_.gaussian(velocity_ned[i], config_.velocity_noise_m_s));
    out.position_std_m = static_cast<float>(config_.position_noise_m);
    out.velocity_std_m_s = static_cast<float>(config_.velocity_noise_m_s);
    out.valid = true;
    return true;
}

}  // namespace sim
