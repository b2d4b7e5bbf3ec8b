#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"
#include "hal/position_fix.hpp"

namespace msg {

// A position fix in local NED (origin at the take-off point).
// One struct from the driver to the topic: the HAL's sample is the message.
using SensorPositionFix = hal::PositionFixSample;

}  // namespace msg

// Printed by `listener` (found by argument-dependent lookup on the HAL type).
namespace hal {

inline void print_fields(const PositionFixSample& m, core::Printer& out) {
    msg::print_vec3(out, "position_m", m.position_m);
    msg::print_vec3(out, "velocity_m_s", m.velocity_m_s);
    msg::print_float(out, "position_std", m.position_std_m);
    msg::print_float(out, "velocity_std", m.velocity_std_m_s);
    msg::print_bool(out, "valid", m.valid);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const PositionFixSample& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("position_m", m.position_m);
    v("velocity_m_s", m.velocity_m_s);
    v("position_std_m", m.position_std_m);
    v("velocity_std_m_s", m.velocity_std_m_s);
    v("valid", m.valid);
}

}  // namespace hal
