#include "drivers/battery/cyphal_battery.hpp"

#include <cmath>

namespace battery {

bool BatteryWire::plausible(const hal::BatterySample& s) {
    if (!std::isfinite(s.current_a) || !std::isfinite(s.voltage_v) || !std::isfinite(s.energy_j) ||
        !std::isfinite(s.full_energy_j))
        return false;
    // A pack being charged in flight would draw a negative current; its energy can be neither
    // negative nor past full (a little past, for the monitor's rounding).
    return s.voltage_v >= 0.f && s.energy_j >= 0.f && s.full_energy_j >= 0.f &&
           (s.full_energy_j == 0.f || s.energy_j <= 1.01f * s.full_energy_j);
}

}  // namespace battery
