#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// The downward sonar. valid is false outside [min, max] (its dead zones) or when stale.
struct DistanceSensor {
    uint64_t timestamp_us = 0;
    float current_distance_m = 0.f;
    float min_distance_m = 0.f;
    float max_distance_m = 0.f;
    bool valid = false;
};

inline void print_fields(const DistanceSensor& m, core::Printer& out) {
    print_float(out, "distance_m", m.current_distance_m);
    print_float(out, "min_m", m.min_distance_m);
    print_float(out, "max_m", m.max_distance_m);
    print_bool(out, "valid", m.valid);
}

}  // namespace msg
