#pragma once
#include <cstdint>

#include "hal/sample_source.hpp"

namespace hal {

// The flight battery as its monitor reports it (UDRAL's electricity source): the terminal
// voltage under the present load, the current drawn, and the energy left and at full charge.
// The monitor, not the flight controller, knows the pack's chemistry and age, so the state of
// charge comes from it (energy_j / full_energy_j) rather than from a voltage table here.
struct BatterySample {
    uint64_t timestamp_us = 0;  // measurement time
    float current_a = 0.f;      // drawn from the pack (positive discharging)
    float voltage_v = 0.f;      // at the terminals, under load
    float energy_j = 0.f;       // left
    float full_energy_j = 0.f;  // when full
};

// The share of the battery's energy left, 0..1; negative when the monitor gives no full energy.
inline float remaining_fraction(const BatterySample& s) {
    return s.full_energy_j > 0.f ? s.energy_j / s.full_energy_j : -1.f;
}

using Battery = SampleSource<BatterySample>;

}  // namespace hal
