#pragma once
#include <cstdint>

#include "hal/clock.hpp"

namespace simhal {

// Mission time is owned by the simulator (lockstep): it moves only when the simulation advances
// it, so a run does not depend on how fast the host is. Profiling time is the host's and only
// feeds `top`.
class SimClock : public hal::Clock {
public:
    uint64_t now_us() const override { return now_us_; }
    uint64_t profile_ns() const override;
    void advance_us(uint64_t us) { now_us_ += us; }
    void set_us(uint64_t us) { now_us_ = us; }

private:
    uint64_t now_us_ = 0;
    // The time-stamp counter's readings scaled to the steady clock (see sim_clock.cpp).
    mutable uint64_t base_tsc_ = 0;
    mutable uint64_t base_ns_ = 0;
    mutable double ns_per_tick_ = 0;
    mutable uint64_t readings_ = 0;
    mutable uint64_t last_ns_ = 0;
};

}  // namespace simhal
