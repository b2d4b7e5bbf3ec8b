#include "sim_host/world/baro_model.hpp"

#include <cmath>

namespace sim {
namespace {

constexpr double kSeaLevelTemperatureK = 288.15;
constexpr double kSeaLevelPressurePa = 101325.0;
constexpr double kLapseRateKPerM = 0.0065;
constexpr double kGravity = 9.80665;           // standard, m/s^2
constexpr double kGasConstantAir = 287.05287;  // J / (kg K), dry air

}  // namespace

double isa_temperature_k(double altitude_m) { return kSeaLevelTemperatureK - kLapseRateKPerM * altitude_m; }

double isa_pressure_pa(double altitude_m) {
    const double exponent = kGravity / (kGasConstantAir * kLapseRateKPerM);  // 5.25588
    return kSeaLevelPressurePa * std::pow(isa_temperature_k(altitude_m) / kSeaLevelTemperatureK, exponent);
}

BaroModel::BaroModel(const BaroConfig& config, uint64_t seed)
    : config_(config), schedule_(config.rate_hz), rng_(Rng::stream(seed, kStream)) {}

bool BaroModel::step(uint64_t now_us, double height_m, hal::BaroSample& out) {
    if (!schedule_.due(now_us)) return false;
    const double altitude_m = config_.field_altitude_m + height_m;
    const double t_s = static_cast<double>(now_us) * 1e-6;
    const double bias_pa = config_.offset_pa + config_.drift_pa_s * t_s;
    // Drawn only when asked for, pressure then temperature: a noiseless barometer draws nothing.
    const double p_noise = config_.noise_pa > 0.0 ? rng_.gaussian(0.0, config_.noise_pa) : 0.0;
    const double t_noise = config_.temp_noise_k > 0.0 ? rng_.gaussian(0.0, config_.temp_noise_k) : 0.0;
    out.timestamp_us = now_us;
    out.pressure_pa = static_cast<float>(isa_pressure_pa(altitude_m) + bias_pa + p_noise);
    out.temperature_k = static_cast<float>(isa_temperature_k(altitude_m) + config_.temp_offset_k + t_noise);
    out.pressure_var_pa2 = static_cast<float>(config_.noise_pa * config_.noise_pa);
    out.temperature_var_k2 = static_cast<float>(config_.temp_noise_k * config_.temp_noise_k);
    return true;
}

}  // namespace sim
