#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"
#include "hal/magnetometer.hpp"

namespace msg {

// One magnetometer sample in body FRD, gauss, as the board delivers it.
// One struct from the driver to the topic: the HAL's sample is the message.
using SensorMag = hal::MagSample;

}  // namespace msg

// Printed by `listener` (found by argument-dependent lookup on the HAL type).
namespace hal {

inline void print_fields(const MagSample& m, core::Printer& out) { msg::print_vec3(out, "field_gauss", m.field_gauss); }

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const MagSample& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("field_gauss", m.field_gauss);
}

}  // namespace hal
