#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/position_fix.hpp"
#include "sim_host/world/delay_line.hpp"
#include "sim_host/world/fault_window.hpp"
#include "sim_host/world/frames.hpp"
#include "sim_host/world/rng.hpp"
#include "sim_host/world/schedule.hpp"
#include "sim_host/world/profiled.hpp"

namespace sim {

// Faults of the receiver (all off by default). None draws a random number: a run with one keeps
// the same noise sequence as without, and a run without is unchanged.
struct PositionFixFaults {
    FaultWindow lost;  // no fix is delivered while it lasts (whenever it was measured)
    // Fixes measured in the window have their noise times degraded_factor; the receiver does not
    // know, so the standard deviations it reports stay the nominal ones.
    FaultWindow degraded;
    double degraded_factor = 5.0;
    // Fixes measured in the window are offset by (north, east): a jump and, at its end, the jump back.
    FaultWindow jump{-1.0, 100000.0};
    double jump_north_m = 5.0;
    double jump_east_m = 0.0;
};

struct PositionFixConfig {
    double rate_hz = 10.0;
    double position_noise_m = 0.05;  // per axis, standard deviation
    double velocity_noise_m_s = 0.05;
    // From the instant measured to the instant the firmware may read it (receiver processing and
    // transport). The sample keeps its measurement time as its timestamp.
    double delay_s = 0.1;
    PositionFixFaults faults;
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
    SIM_PROFILED bool step(uint64_t now_us, const Vec3& position_ned, const Vec3& velocity_ned,
                           hal::PositionFixSample& out);

    size_t pending() const { return pending_.size(); }
    uint32_t dropped() const { return pending_.dropped(); }
    uint32_t lost_to_fault() const { return lost_; }

private:
    PositionFixConfig config_;
    Rng& rng_;
    Schedule schedule_;
    uint64_t delay_us_;
    DelayLine<hal::PositionFixSample, kMaxPending> pending_;
    uint32_t lost_ = 0;
};

}  // namespace sim
