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

}  // namespace hal
