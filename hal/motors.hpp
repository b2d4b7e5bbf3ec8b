#pragma once
#include <cstdint>

namespace hal {

// Quad-X, PX4 numbering: 1 front-right (CCW), 2 rear-left (CCW), 3 front-left (CW), 4 rear-right (CW).
struct MotorCommand {
    static constexpr int kCount = 4;
    uint64_t timestamp_us = 0;
    float throttle[kCount] = {};  // normalised 0..1
    bool armed = false;
};

class Motors {
public:
    virtual ~Motors() = default;
    virtual void write(const MotorCommand& command) = 0;
};

}  // namespace hal
