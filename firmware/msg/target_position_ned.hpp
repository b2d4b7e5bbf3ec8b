#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// One detection of the target transformed into local NED, with its 3x3 covariance (row-major)
// propagated from the pixel and distance noise.
struct TargetPositionNed {
    uint64_t timestamp_us = 0;
    float position_m[3] = {};
    float covariance_m2[9] = {};
};

inline void print_fields(const TargetPositionNed& m, core::Printer& out) {
    print_vec3(out, "position_m", m.position_m);
    print_vec3(out, "cov row 0", &m.covariance_m2[0]);
    print_vec3(out, "cov row 1", &m.covariance_m2[3]);
    print_vec3(out, "cov row 2", &m.covariance_m2[6]);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const TargetPositionNed& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("position_m", m.position_m);
    v("covariance_m2", m.covariance_m2);
}

}  // namespace msg
