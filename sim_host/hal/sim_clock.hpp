#pragma once
#include <chrono>
#include <cstdint>

#include "hal/clock.hpp"

namespace simhal {

// Mission time is owned by the simulator (lockstep): it moves only when the simulation advances
// it, so a run does not depend on how fast the host is. Profiling time is the host's steady clock
// and only feeds `top`.
class SimClock : public hal::Clock {
public:
    uint64_t now_us() const override { return now_us_; }
    uint64_t profile_ns() const override {
        return static_cast<uint64_t>(
            std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
                .count());
    }
    void advance_us(uint64_t us) { now_us_ += us; }
    void set_us(uint64_t us) { now_us_ = us; }

private:
    uint64_t now_us_ = 0;
};

}  // namespace simhal
