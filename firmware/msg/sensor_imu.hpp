#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"
#include "hal/imu.hpp"

namespace msg {

// One IMU sample as the board delivers it (body FRD, specific force: -g on z at rest).
// One struct from the driver to the topic: the HAL's sample is the message.
using SensorImu = hal::ImuSample;

}  // namespace msg

// Printed by `listener` (found by argument-dependent lookup on the HAL type).
namespace hal {

inline void print_fields(const ImuSample& m, core::Printer& out) {
    msg::print_vec3(out, "gyro_rad_s", m.gyro_rad_s);
    msg::print_vec3(out, "accel_m_s2", m.accel_m_s2);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const ImuSample& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("gyro_rad_s", m.gyro_rad_s);
    v("accel_m_s2", m.accel_m_s2);
}

}  // namespace hal
