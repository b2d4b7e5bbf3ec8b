#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// Velocity command in local NED, the position controller's output and the velocity loop's input.
struct VelocitySetpoint {
    uint64_t timestamp_us = 0;
    float velocity_m_s[3] = {};
    float accel_ff_m_s2[3] = {};  // fed forward past the velocity loop's PID (a turning target's)
    float yaw_rad = 0.f;          // NaN: yaw left free
};

inline void print_fields(const VelocitySetpoint& m, core::Printer& out) {
    print_vec3(out, "velocity_m_s", m.velocity_m_s);
    print_vec3(out, "accel_ff", m.accel_ff_m_s2);
    print_float(out, "yaw_rad", m.yaw_rad);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const VelocitySetpoint& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("velocity_m_s", m.velocity_m_s);
    v("accel_ff_m_s2", m.accel_ff_m_s2);
    v("yaw_rad", m.yaw_rad);
}

}  // namespace msg
