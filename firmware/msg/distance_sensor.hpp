#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"
#include "hal/range_finder.hpp"

namespace msg {

// The downward sonar. valid is false outside [min, max] (its dead zones) or when stale.
// One struct from the driver to the topic: the HAL's sample is the message.
using DistanceSensor = hal::RangeSample;

}  // namespace msg

// Printed by `listener` (found by argument-dependent lookup on the HAL type).
namespace hal {

inline void print_fields(const RangeSample& m, core::Printer& out) {
    msg::print_float(out, "distance_m", m.distance_m);
    msg::print_float(out, "min_m", m.min_range_m);
    msg::print_float(out, "max_m", m.max_range_m);
    msg::print_bool(out, "valid", m.valid);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const RangeSample& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("distance_m", m.distance_m);
    v("min_range_m", m.min_range_m);
    v("max_range_m", m.max_range_m);
    v("valid", m.valid);
}

}  // namespace hal
