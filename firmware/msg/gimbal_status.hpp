#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// Measured gimbal angles (yaw about body z, then pitch; pitch -pi/2 looks straight down).
struct GimbalStatus {
    uint64_t timestamp_us = 0;
    float pitch_rad = 0.f;
    float yaw_rad = 0.f;
    bool online = false;
};

inline void print_fields(const GimbalStatus& m, core::Printer& out) {
    print_float(out, "pitch_rad", m.pitch_rad);
    print_float(out, "yaw_rad", m.yaw_rad);
    print_bool(out, "online", m.online);
}

}  // namespace msg
