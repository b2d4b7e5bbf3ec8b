#pragma once
#include <cmath>

#include "sim_host/world/frames.hpp"

namespace sim {

// A steady, uniform wind. Direction as ArduPilot's SIM_WIND_DIR and a weather report give it:
// where the wind comes FROM, degrees from north towards east (a 90 deg wind blows from the
// east towards the west). It acts on the vehicle only through its drag, which sees the air's
// velocity relative to the airframe; it adds no random draws, so every seed's world stays the same.
// Turbulence (turbulence.hpp) is added on top only when turbulence_w20_m_s is above zero: it is
// then the wind speed at 20 ft that sets the Dryden intensities (MIL-HDBK-1797 gives 15 kt,
// 7.7 m/s, for light turbulence, 30 kt moderate, 45 kt severe), and its draws change the seed's world.
struct WindConfig {
    double speed_m_s = 0.0;
    double direction_deg = 0.0;
    double turbulence_w20_m_s = 0.0;  // 0 = no turbulence

    // The air's velocity over the ground, NED.
    Vec3 velocity_ned() const {
        const double from = direction_deg * M_PI / 180.0;
        return Vec3(-speed_m_s * std::cos(from), -speed_m_s * std::sin(from), 0.0);
    }
};

}  // namespace sim
