#pragma once

namespace sim {

// What the referee judges a run's outcome by (SIM_FENCE_RAD, SIM_CRASH_VZ, SIM_CRASH_TILT):
// simulator parameters because they are facts of the simulated world's truth, not firmware
// settings. A plain struct, so the referee (which needs no simulator) can take it too.
struct OutcomeLimits {
    double geofence_radius_m = 300.0;       // horizontal, from where the vehicle stood at the start
    double crash_vertical_speed_m_s = 3.0;  // a touchdown faster than this (downwards, relative to the surface)
    double crash_tilt_deg = 60.0;           // tilted past this while touching anything
};

}  // namespace sim
