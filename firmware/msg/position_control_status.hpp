#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// The position controller's view of its goal: distance to the setpoint and whether it is inside
// the acceptance radius.
struct PositionControlStatus {
    uint64_t timestamp_us = 0;
    float distance_m = 0.f;
    bool goal_reached = false;
    bool limited = false;  // the speed limit cut the commanded velocity
};

inline void print_fields(const PositionControlStatus& m, core::Printer& out) {
    print_float(out, "distance_m", m.distance_m);
    print_bool(out, "goal_reached", m.goal_reached);
    print_bool(out, "limited", m.limited);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const PositionControlStatus& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("distance_m", m.distance_m);
    v("goal_reached", m.goal_reached);
    v("limited", m.limited);
}

}  // namespace msg
