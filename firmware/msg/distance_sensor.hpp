#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"
#include "hal/range_finder.hpp"

namespace msg {

// The downward sonar. valid is false outside [min, max] (its dead zones) or when stale.
// One struct from the driver to the topic: the HAL's sample is the message.
using DistanceSensor = hal::RangeSample;

// The sonar's latest real reading (inside its range) and when it was taken. Below its minimum
// range the sonar reads nothing, so a reader near the ground lets the last one stand a while.
struct LastEcho {
    float distance_m = -1.f;  // negative: none yet
    uint64_t time_us = 0;

    void take(const DistanceSensor& s) {
        if (!s.valid) return;
        distance_m = s.distance_m;
        time_us = s.timestamp_us;
    }
    // At most max_m away, taken less than max_age_us before now.
    bool within(float max_m, uint64_t now_us, uint64_t max_age_us) const {
        return distance_m >= 0.f && distance_m <= max_m && now_us >= time_us && now_us - time_us < max_age_us;
    }
};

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
