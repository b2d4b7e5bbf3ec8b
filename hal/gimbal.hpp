#pragma once
#include <cstdint>

namespace hal {

// Two-axis gimbal: yaw about body z, then pitch about the yawed y axis. Pitch 0 looks forward,
// -pi/2 looks straight down.
struct GimbalStatus {
    uint64_t timestamp_us = 0;
    float pitch_rad = 0.f;
    float yaw_rad = 0.f;
    bool online = false;  // false when the gimbal has gone silent
};

class Gimbal {
public:
    virtual ~Gimbal() = default;
    virtual void command(float pitch_rad, float yaw_rad) = 0;
    virtual GimbalStatus status() const = 0;
};

}  // namespace hal
