#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// One IMU sample as the board delivers it (body FRD, specific force: -g on z at rest).
struct SensorImu {
    uint64_t timestamp_us = 0;
    float gyro_rad_s[3] = {};
    float accel_m_s2[3] = {};
};

inline void print_fields(const SensorImu& m, core::Printer& out) {
    print_vec3(out, "gyro_rad_s", m.gyro_rad_s);
    print_vec3(out, "accel_m_s2", m.accel_m_s2);
}

}  // namespace msg
