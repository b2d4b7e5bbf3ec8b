#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// Arming state and flight mode, published by the control module.
struct VehicleStatus {
    enum class Mode : uint8_t { Disarmed = 0,
                                Idle,
                                Takeoff,
                                Hold,
                                Offboard,
                                Land,
                                Descend };  // level, at a set vertical speed, no position used
    uint64_t timestamp_us = 0;
    Mode mode = Mode::Disarmed;
    bool armed = false;
    bool takeoff_done = false;  // set when a take-off reached its height (stays until next one)
    uint32_t commands_rejected = 0;
};

// The modes in which the vehicle flies (the control loops run, the motors lift): one definition
// for the control module and for whatever asks "is it in the air".
inline bool is_flight_mode(VehicleStatus::Mode m) {
    using M = VehicleStatus::Mode;
    return m == M::Takeoff || m == M::Hold || m == M::Offboard || m == M::Land || m == M::Descend;
}

inline const char* mode_name(VehicleStatus::Mode m) {
    switch (m) {
        case VehicleStatus::Mode::Disarmed: return "disarmed";
        case VehicleStatus::Mode::Idle: return "idle";
        case VehicleStatus::Mode::Takeoff: return "takeoff";
        case VehicleStatus::Mode::Hold: return "hold";
        case VehicleStatus::Mode::Offboard: return "offboard";
        case VehicleStatus::Mode::Land: return "land";
        case VehicleStatus::Mode::Descend: return "descend";
    }
    return "?";
}

inline void print_fields(const VehicleStatus& m, core::Printer& out) {
    out.printf("  %-14s %s\n", "mode", mode_name(m.mode));
    print_bool(out, "armed", m.armed);
    print_bool(out, "takeoff_done", m.takeoff_done);
    print_uint(out, "cmd_rejected", m.commands_rejected);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const VehicleStatus& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("mode", m.mode);
    v("armed", m.armed);
    v("takeoff_done", m.takeoff_done);
    v("commands_rejected", m.commands_rejected);
}

}  // namespace msg
