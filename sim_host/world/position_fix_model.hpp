#pragma once
#include <cstdint>

#include "hal/position_fix.hpp"
#include "sim_host/world/frames.hpp"
#include "sim_host/world/rng.hpp"
#include "sim_host/world/schedule.hpp"

namespace sim {

struct PositionFixConfig {
    double rate_hz = 10.0;
    double position_noise_m = 0.05;     // per axis, standard deviation
    double velocity_noise_m_s = 0.05;
};

// Local NED position and velocity with white Gaussian noise; the fix reports its own noise level.
class PositionFixModel {
public:
    PositionFixModel(const PositionFixConfig& config, Rng& rng)
        : config_(config), rng_(rng), schedule_(config.rate_hz) {}

    bool step(uint64_t now_us, const Vec3& position_ned, const Vec3& velocity_ned,
              hal::PositionFixSample& out);

private:
    PositionFixConfig config_;
    Rng& rng_;
    Schedule schedule_;
};

}  // namespace sim
