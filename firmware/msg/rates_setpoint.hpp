#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// Desired body rates (FRD, rad/s) and normalised collective thrust.
struct RatesSetpoint {
    uint64_t timestamp_us = 0;
    float rates_rad_s[3] = {};
    float thrust = 0.f;
};

inline void print_fields(const RatesSetpoint& m, core::Printer& out) {
    print_vec3(out, "rates_rad_s", m.rates_rad_s);
    print_float(out, "thrust", m.thrust);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const RatesSetpoint& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("rates_rad_s", m.rates_rad_s);
    v("thrust", m.thrust);
}

}  // namespace msg
