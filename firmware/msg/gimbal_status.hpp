#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"
#include "hal/gimbal.hpp"

namespace msg {

// Measured gimbal angles (yaw about body z, then pitch; pitch -pi/2 looks straight down).
// One struct from the driver to the topic: the HAL's sample is the message.
using GimbalStatus = hal::GimbalStatus;

}  // namespace msg

// Printed by `listener` (found by argument-dependent lookup on the HAL type).
namespace hal {

inline void print_fields(const GimbalStatus& m, core::Printer& out) {
    msg::print_float(out, "pitch_rad", m.pitch_rad);
    msg::print_float(out, "yaw_rad", m.yaw_rad);
    msg::print_bool(out, "online", m.online);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const GimbalStatus& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("pitch_rad", m.pitch_rad);
    v("yaw_rad", m.yaw_rad);
    v("online", m.online);
}

}  // namespace hal
