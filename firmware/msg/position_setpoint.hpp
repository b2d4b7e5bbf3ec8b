#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// Where the active mission phase wants the vehicle: a position in local NED with an optional
// velocity feed-forward (the follower uses the target's velocity) and a speed limit (0: the
// position controller's own limit).
struct PositionSetpoint {
    uint64_t timestamp_us = 0;
    float position_m[3] = {};
    float velocity_ff_m_s[3] = {};
    float accel_ff_m_s2[3] = {};  // acceleration to feed forward (a turning target's), NED
    float max_speed_m_s = 0.f;
    float yaw_rad = 0.f;  // NaN: yaw left free (held where it is, whatever turns the vehicle)
};

inline void print_fields(const PositionSetpoint& m, core::Printer& out) {
    print_vec3(out, "position_m", m.position_m);
    print_vec3(out, "velocity_ff", m.velocity_ff_m_s);
    print_float(out, "max_speed", m.max_speed_m_s);
    print_float(out, "yaw_rad", m.yaw_rad);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const PositionSetpoint& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("position_m", m.position_m);
    v("velocity_ff_m_s", m.velocity_ff_m_s);
    v("accel_ff_m_s2", m.accel_ff_m_s2);
    v("max_speed_m_s", m.max_speed_m_s);
    v("yaw_rad", m.yaw_rad);
}

}  // namespace msg
