#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// The land detector's verdict, from the firmware's own signals (no ground-truth contact).
struct VehicleLandDetected {
    uint64_t timestamp_us = 0;
    bool maybe_landed = false;  // all conditions hold, not yet for the full trigger time
    bool landed = false;
};

inline void print_fields(const VehicleLandDetected& m, core::Printer& out) {
    print_bool(out, "maybe_landed", m.maybe_landed);
    print_bool(out, "landed", m.landed);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const VehicleLandDetected& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("maybe_landed", m.maybe_landed);
    v("landed", m.landed);
}

}  // namespace msg
