#pragma once
#include <cstdint>

namespace hal {

// The tracked target as the vehicle reports it to the outside world (a ground station, a
// companion computer; in HIL the simulator's referee, which cannot see inside the board).
struct TargetTelemetry {
    uint64_t timestamp_us = 0;  // of the estimate
    float position_m[3] = {};   // local NED
    float velocity_m_s[3] = {};
    float var_position_m2[3] = {};
    bool valid = false;  // the filter is initialised and has been corrected by a detection
};

// The vehicle's downlink. Sending is fire-and-forget: a full link drops, never blocks.
class Telemetry {
public:
    virtual ~Telemetry() = default;
    virtual void send_target(const TargetTelemetry& estimate, uint64_t now_us) = 0;
};

}  // namespace hal
