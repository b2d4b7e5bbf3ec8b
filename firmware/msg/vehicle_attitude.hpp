#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// Estimated attitude: quaternion w, x, y, z rotating body FRD into local NED, the bias-corrected
// body rates and the estimated gyro bias.
struct VehicleAttitude {
    uint64_t timestamp_us = 0;
    float q[4] = {1.f, 0.f, 0.f, 0.f};
    float rates_rad_s[3] = {};
    float gyro_bias_rad_s[3] = {};
};

inline void print_fields(const VehicleAttitude& m, core::Printer& out) {
    out.printf("  %-14s %10.5f %10.5f %10.5f %10.5f\n", "q (w x y z)", static_cast<double>(m.q[0]),
               static_cast<double>(m.q[1]), static_cast<double>(m.q[2]), static_cast<double>(m.q[3]));
    print_vec3(out, "rates_rad_s", m.rates_rad_s);
    print_vec3(out, "gyro_bias", m.gyro_bias_rad_s);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const VehicleAttitude& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("q", m.q);
    v("rates_rad_s", m.rates_rad_s);
    v("gyro_bias_rad_s", m.gyro_bias_rad_s);
}

}  // namespace msg
