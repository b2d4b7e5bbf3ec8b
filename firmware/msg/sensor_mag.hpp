#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// One magnetometer sample in body FRD, gauss, as the board delivers it.
struct SensorMag {
    uint64_t timestamp_us = 0;
    float field_gauss[3] = {};
};

inline void print_fields(const SensorMag& m, core::Printer& out) { print_vec3(out, "field_gauss", m.field_gauss); }

}  // namespace msg
