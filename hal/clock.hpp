#pragma once
#include <cstdint>

namespace hal {

// Two time bases. now_us() is mission time: it drives every decision the firmware makes and, in
// SITL, is owned by the simulator (lockstep), so the same seed gives the same flight. profile_ns()
// only measures how long code takes to run (wall clock on the host, cycle counter on a board); it
// must never feed back into behaviour, or determinism is lost.
class Clock {
public:
    virtual ~Clock() = default;
    virtual uint64_t now_us() const = 0;
    virtual uint64_t profile_ns() const = 0;
};

}  // namespace hal
