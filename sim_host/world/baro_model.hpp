#pragma once
#include <cstdint>

#include "hal/baro.hpp"
#include "sim_host/world/rng.hpp"
#include "sim_host/world/schedule.hpp"

namespace sim {

// The International Standard Atmosphere's troposphere (ISO 2533, up to 11 km geopotential
// altitude): 288.15 K and 101325 Pa at sea level, the temperature falling 6.5 K a kilometre,
// the pressure p0 (T / T0)^(g0 / (R L)) of the hydrostatic balance of a gas at that lapse rate.
double isa_temperature_k(double altitude_m);
double isa_pressure_pa(double altitude_m);

// A MEMS barometer (MS5611-class) on the vehicle: the ISA's static pressure at the true
// altitude (SIM_BARO_ALT0 above sea level at the ground plane, plus the height), with a
// constant offset (SIM_BARO_OFF_PA), a slow linear drift (SIM_BARO_DRIFT, as a part's
// temperature and package stress move it in flight) and white noise (SIM_BARO_NOISE); its
// temperature is the air's plus the self-heating of the part (SIM_BARO_T_OFF) with noise
// (SIM_BARO_T_NOISE). The sample carries the noise variances.
//
// Its noise comes from a generator of its own, seeded from the run's one seed (Rng::stream):
// the barometer's draws leave every other model's sequence as it was, so adding it changed no
// flight, and a flight that ignores it stays the same whether it is on or off.
struct BaroConfig {
    double rate_hz = 50.0;          // SIM_BARO_RATE (0 = no barometer)
    double field_altitude_m = 0.0;  // SIM_BARO_ALT0: the ground plane's altitude above sea level
    double offset_pa = 0.0;         // SIM_BARO_OFF_PA: the part's constant error
    double drift_pa_s = 0.01;       // SIM_BARO_DRIFT: 36 Pa (3 m) an hour
    double noise_pa = 1.0;          // SIM_BARO_NOISE: standard deviation, about 8 cm
    double temp_offset_k = 5.0;     // SIM_BARO_T_OFF: the part warmer than the air
    double temp_noise_k = 0.05;     // SIM_BARO_T_NOISE
};

class BaroModel {
public:
    BaroModel(const BaroConfig& config, uint64_t seed);

    // True when a sample is due at now_us, then written to out (stamped now_us) for the vehicle
    // at height_m above the ground plane.
    bool step(uint64_t now_us, double height_m, hal::BaroSample& out);
    const BaroConfig& config() const { return config_; }

    // The generator's stream number, for Rng::stream (any constant other models do not use).
    static constexpr uint64_t kStream = 0xBA50;

private:
    BaroConfig config_;
    Schedule schedule_;
    Rng rng_;
};

}  // namespace sim
