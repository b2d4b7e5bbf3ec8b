#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"
#include "hal/battery.hpp"

namespace msg {

// The flight battery as its monitor reports it. One struct from the driver to the topic: the
// HAL's sample is the message.
using BatteryStatus = hal::BatterySample;

}  // namespace msg

// Printed by `listener` (found by argument-dependent lookup on the HAL type).
namespace hal {

inline void print_fields(const BatterySample& m, core::Printer& out) {
    msg::print_float(out, "voltage_v", m.voltage_v);
    msg::print_float(out, "current_a", m.current_a);
    msg::print_float(out, "energy_j", m.energy_j);
    msg::print_float(out, "full_energy_j", m.full_energy_j);
    msg::print_float(out, "remaining", remaining_fraction(m));
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const BatterySample& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("current_a", m.current_a);
    v("voltage_v", m.voltage_v);
    v("energy_j", m.energy_j);
    v("full_energy_j", m.full_energy_j);
}

}  // namespace hal
