#pragma once
#include <cstdint>

#include "firmware/msg/mission_phase.hpp"
#include "firmware/msg/print_helpers.hpp"

namespace msg {

// What one phase module says about its phase (trajectory, sonar landing, follower): its own
// state name, progress, and whether it finished or failed. The mission hands over on done.
struct PhaseReport {
    uint64_t timestamp_us = 0;
    MissionPhase phase = MissionPhase::Idle;
    uint32_t phase_seq = 0;  // the mission_status.phase_seq this report belongs to
    uint8_t state = 0;       // module-specific state number
    const char* state_name = "";
    float progress[3] = {};  // module-specific: waypoint index, platform centre estimate, ...
    bool done = false;
    bool failed = false;
};

inline void print_fields(const PhaseReport& m, core::Printer& out) {
    out.printf("  %-14s %s\n", "phase", phase_name(m.phase));
    print_uint(out, "phase_seq", m.phase_seq);
    out.printf("  %-14s %s (%u)\n", "state", m.state_name ? m.state_name : "", static_cast<unsigned>(m.state));
    print_vec3(out, "progress", m.progress);
    print_bool(out, "done", m.done);
    print_bool(out, "failed", m.failed);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const PhaseReport& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("phase", m.phase);
    v("phase_seq", m.phase_seq);
    v("state", m.state);
    v("state_name", m.state_name);
    v("progress", m.progress);
    v("done", m.done);
    v("failed", m.failed);
}

}  // namespace msg
