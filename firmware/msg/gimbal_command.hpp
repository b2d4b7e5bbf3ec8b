#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// Angles for the gimbal (the app hands them to hal::Gimbal::command): yaw about body z, then
// pitch about the yawed y axis; pitch -pi/2 looks straight down.
struct GimbalCommand {
    uint64_t timestamp_us = 0;
    float pitch_rad = 0.f;
    float yaw_rad = 0.f;
    bool automatic = false;
};

inline void print_fields(const GimbalCommand& m, core::Printer& out) {
    print_float(out, "pitch_rad", m.pitch_rad);
    print_float(out, "yaw_rad", m.yaw_rad);
    print_bool(out, "automatic", m.automatic);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const GimbalCommand& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("pitch_rad", m.pitch_rad);
    v("yaw_rad", m.yaw_rad);
    v("automatic", m.automatic);
}

}  // namespace msg
