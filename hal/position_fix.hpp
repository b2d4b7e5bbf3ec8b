#pragma once
#include <cstdint>

namespace hal {

// A position fix already expressed in the local NED frame (origin at the take-off point), as a
// GNSS receiver with a set home, or a motion-capture system, would give it.
struct PositionFixSample {
    uint64_t timestamp_us = 0;
    float position_m[3] = {};
    float velocity_m_s[3] = {};
    float position_std_m = 0.f;
    float velocity_std_m_s = 0.f;
    bool valid = false;
};

class PositionFix {
public:
    virtual ~PositionFix() = default;
    virtual bool read(PositionFixSample& out) = 0;
};

}  // namespace hal
