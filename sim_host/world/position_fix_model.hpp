#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/position_fix.hpp"
#include "sim_host/world/delay_line.hpp"
#include "sim_host/world/frames.hpp"
#include "sim_host/world/rng.hpp"
#include "sim_host/world/schedule.hpp"

namespace sim {

struct PositionFixConfig {
    double rate_hz = 10.0;
    double position_noise_m = 0.05;  // per axis, standard deviation
    double velocity_noise_m_s = 0.05;
    // From the instant measured to the instant the firmware may read it (receiver processing and
    // transport). The sample keeps its measurement time as its timestamp.
    double delay_s = 0.1;
};

// Local NED position and velocity with white Gaussian noise; the fix reports its own noise level.
// Each fix is measured on the schedule and handed out delay_s later, stamped with the time it
// was measured, as a receiver's solution reaches a flight controller.
class PositionFixModel {
public:
    // Enough for the largest delay (SIM_POS_DELAY 0.5 s) at the highest rate (SIM_POS_RATE 100 Hz).
    static constexpr size_t kMaxPending = 64;

    PositionFixModel(const PositionFixConfig& config, Rng& rng);

    // Called once per physics step with that step's truth; true when a fix fell due (at most one
    // per step), written to out.
    bool step(uint64_t now_us, const Vec3& position_ned, const Vec3& velocity_ned,
              hal::PositionFixSample& out);

    size_t pending() const { return pending_.size(); }
    uint32_t dropped() const { return pending_.dropped(); }

private:
    PositionFixConfig config_;
    Rng& rng_;
    Schedule schedule_;
    uint64_t delay_us_;
    DelayLine<hal::PositionFixSample, kMaxPending> pending_;
};

}  // namespace sim
