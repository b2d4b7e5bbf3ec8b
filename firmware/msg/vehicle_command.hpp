#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// A request to the control module's flight-mode logic (arming, take-off, hold, land, offboard).
struct VehicleCommand {
    enum class Command : uint8_t { None = 0,
                                   Arm,
                                   Disarm,
                                   Takeoff,
                                   Hold,
                                   Land,
                                   Offboard,
                                   Descend };
    uint64_t timestamp_us = 0;
    Command command = Command::None;
    // Takeoff: height above the take-off point in metres (positive up); Descend: speed in m/s.
    float param = 0.f;
};

inline const char* command_name(VehicleCommand::Command c) {
    switch (c) {
        case VehicleCommand::Command::None: return "none";
        case VehicleCommand::Command::Arm: return "arm";
        case VehicleCommand::Command::Disarm: return "disarm";
        case VehicleCommand::Command::Takeoff: return "takeoff";
        case VehicleCommand::Command::Hold: return "hold";
        case VehicleCommand::Command::Land: return "land";
        case VehicleCommand::Command::Offboard: return "offboard";
        case VehicleCommand::Command::Descend: return "descend";
    }
    return "?";
}

inline void print_fields(const VehicleCommand& m, core::Printer& out) {
    out.printf("  %-14s %s\n", "command", command_name(m.command));
    print_float(out, "param", m.param);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const VehicleCommand& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("command", m.command);
    v("param", m.param);
}

}  // namespace msg
