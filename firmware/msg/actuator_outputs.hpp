#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// Motor throttles 0..1 in PX4 quad-X numbering (index 0 is motor 1, front-right). The app writes
// them to hal::Motors.
struct ActuatorOutputs {
    static constexpr int kCount = 4;
    uint64_t timestamp_us = 0;
    float throttle[kCount] = {};
    bool armed = false;
    bool saturated = false;  // the mixer had to cut thrust or torque
};

inline void print_fields(const ActuatorOutputs& m, core::Printer& out) {
    out.printf("  %-14s %8.4f %8.4f %8.4f %8.4f\n", "throttle", static_cast<double>(m.throttle[0]),
               static_cast<double>(m.throttle[1]), static_cast<double>(m.throttle[2]),
               static_cast<double>(m.throttle[3]));
    print_bool(out, "armed", m.armed);
    print_bool(out, "saturated", m.saturated);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const ActuatorOutputs& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("throttle", m.throttle);
    v("armed", m.armed);
    v("saturated", m.saturated);
}

}  // namespace msg
