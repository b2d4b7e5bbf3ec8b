#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// A position fix in local NED (origin at the take-off point).
struct SensorPositionFix {
    uint64_t timestamp_us = 0;
    float position_m[3] = {};
    float velocity_m_s[3] = {};
    float position_std_m = 0.f;
    float velocity_std_m_s = 0.f;
    bool valid = false;
};

inline void print_fields(const SensorPositionFix& m, core::Printer& out) {
    print_vec3(out, "position_m", m.position_m);
    print_vec3(out, "velocity_m_s", m.velocity_m_s);
    print_float(out, "position_std", m.position_std_m);
    print_float(out, "velocity_std", m.velocity_std_m_s);
    print_bool(out, "valid", m.valid);
}

}  // namespace msg
