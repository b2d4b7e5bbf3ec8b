#pragma once
#include <cstdint>

#include "firmware/msg/mission_phase.hpp"
#include "firmware/msg/print_helpers.hpp"

namespace msg {

// What a `dronecourse ...` console command asks of the mission module.
struct MissionCommand {
    enum class Request : uint8_t { None = 0,
                                   StartPhase,
                                   FullMission,
                                   Abort };
    uint64_t timestamp_us = 0;
    Request request = Request::None;
    MissionPhase phase = MissionPhase::Idle;
    float position_m[3] = {};  // GotoPosition target
};

inline void print_fields(const MissionCommand& m, core::Printer& out) {
    const char* names[] = {"none", "start_phase", "full_mission", "abort"};
    out.printf("  %-14s %s\n", "request", names[static_cast<int>(m.request) & 3]);
    out.printf("  %-14s %s\n", "phase", phase_name(m.phase));
    print_vec3(out, "position_m", m.position_m);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const MissionCommand& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("request", m.request);
    v("phase", m.phase);
    v("position_m", m.position_m);
}

}  // namespace msg
