#pragma once
#include <cstdint>

namespace sim {

// When an event-type fault is under way: from start_s for duration_s of simulation time. A start
// below zero never comes, as SIM_CAN_BABL_S counts it, so a fault left at its default does nothing.
struct FaultWindow {
    double start_s = -1.0;
    double duration_s = 10.0;

    bool planned() const { return start_s >= 0.0; }
    bool active(double t_s) const { return planned() && t_s >= start_s && t_s < start_s + duration_s; }
    bool active_us(uint64_t now_us) const { return active(static_cast<double>(now_us) * 1e-6); }
};

}  // namespace sim
