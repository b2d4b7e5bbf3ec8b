#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// Desired attitude (w, x, y, z, body->NED) and normalised collective thrust (0..1).
struct AttitudeSetpoint {
    uint64_t timestamp_us = 0;
    float q_d[4] = {1.f, 0.f, 0.f, 0.f};
    float thrust = 0.f;
};

inline void print_fields(const AttitudeSetpoint& m, core::Printer& out) {
    out.printf("  %-14s %10.5f %10.5f %10.5f %10.5f\n", "q_d (w x y z)", static_cast<double>(m.q_d[0]),
               static_cast<double>(m.q_d[1]), static_cast<double>(m.q_d[2]), static_cast<double>(m.q_d[3]));
    print_float(out, "thrust", m.thrust);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const AttitudeSetpoint& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("q_d", m.q_d);
    v("thrust", m.thrust);
}

}  // namespace msg
