#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// Asks the gimbal controller for a mode: manual angles, or automatic pointing at the filtered
// target. Published by the console (`dronecourse gimbal`) and by the follower's search sweep.
struct GimbalRequest {
    uint64_t timestamp_us = 0;
    bool automatic = false;
    float pitch_rad = 0.f;
    float yaw_rad = 0.f;
};

inline void print_fields(const GimbalRequest& m, core::Printer& out) {
    print_bool(out, "automatic", m.automatic);
    print_float(out, "pitch_rad", m.pitch_rad);
    print_float(out, "yaw_rad", m.yaw_rad);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const GimbalRequest& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("automatic", m.automatic);
    v("pitch_rad", m.pitch_rad);
    v("yaw_rad", m.yaw_rad);
}

}  // namespace msg
