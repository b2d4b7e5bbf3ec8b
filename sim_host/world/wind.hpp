#pragma once
#include <cmath>

#include "sim_host/world/frames.hpp"

namespace sim {

// A steady, uniform wind. Direction as ArduPilot's SIM_WIND_DIR and a weather report give it:
// where the wind comes FROM, degrees from north towards east (a 90 deg wind blows from the
// east towards the west). It acts on the vehicle only through its drag, which sees the air's
// velocity relative to the airframe; it adds no random draws, so every seed's world stays the same.
struct WindConfig {
    double speed_m_s = 0.0;
    double direction_deg = 0.0;

    // The air's velocity over the ground, NED.
    Vec3 velocity_ned() const {
        const double from = direction_deg * M_PI / 180.0;
        return Vec3(-speed_m_s * std::cos(from), -speed_m_s * std::sin(from), 0.0);
    }
};

}  // namespace sim
