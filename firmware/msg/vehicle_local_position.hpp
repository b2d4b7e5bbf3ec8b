#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// Estimated position, velocity and acceleration in local NED (metres, origin at take-off).
struct VehicleLocalPosition {
    uint64_t timestamp_us = 0;
    float position_m[3] = {};
    float velocity_m_s[3] = {};
    float acceleration_m_s2[3] = {};
    bool valid = false;  // false until the first position fix has been fused
};

inline void print_fields(const VehicleLocalPosition& m, core::Printer& out) {
    print_vec3(out, "position_m", m.position_m);
    print_vec3(out, "velocity_m_s", m.velocity_m_s);
    print_vec3(out, "accel_m_s2", m.acceleration_m_s2);
    print_bool(out, "valid", m.valid);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const VehicleLocalPosition& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("position_m", m.position_m);
    v("velocity_m_s", m.velocity_m_s);
    v("acceleration_m_s2", m.acceleration_m_s2);
    v("valid", m.valid);
}

}  // namespace msg
