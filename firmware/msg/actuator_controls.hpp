#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// Normalised torques about body x, y, z (-1..1) and collective thrust (0..1): the mixer's input.
struct ActuatorControls {
    uint64_t timestamp_us = 0;
    float torque[3] = {};
    float thrust = 0.f;
};

inline void print_fields(const ActuatorControls& m, core::Printer& out) {
    print_vec3(out, "torque", m.torque);
    print_float(out, "thrust", m.thrust);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const ActuatorControls& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("torque", m.torque);
    v("thrust", m.thrust);
}

}  // namespace msg
