#pragma once
#include <cstdint>

#include "firmware/msg/mission_phase.hpp"
#include "firmware/msg/print_helpers.hpp"

namespace msg {

struct MissionStatus {
    uint64_t timestamp_us = 0;
    MissionPhase phase = MissionPhase::Idle;
    bool full_mission = false;  // false: a single phase started alone from the console
    uint64_t phase_start_us = 0;
    uint32_t phase_seq = 0;  // bumps on every hand-over, so a phase module can reset on re-entry
};

inline void print_fields(const MissionStatus& m, core::Printer& out) {
    out.printf("  %-14s %s\n", "phase", phase_name(m.phase));
    print_bool(out, "full_mission", m.full_mission);
    out.printf("  %-14s %.3f s\n", "phase_start", static_cast<double>(m.phase_start_us) * 1e-6);
    print_uint(out, "phase_seq", m.phase_seq);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const MissionStatus& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("phase", m.phase);
    v("full_mission", m.full_mission);
    v("phase_start_us", m.phase_start_us);
    v("phase_seq", m.phase_seq);
}

}  // namespace msg
