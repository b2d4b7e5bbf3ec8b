#include "sim_host/world/battery_model.hpp"

#include <algorithm>
#include <cmath>

namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A LiPo cell's resting voltage over its state of charge (typical published curves: the knee
// below 10 %, the flat middle, the climb to 4.2 V at full). Linear between the points.
struct CurvePoint {
    double soc;
    double volt;
};
constexpr CurvePoint kCurve[] = {{0.00, 3.00}, {0.05, 3.30}, {0.10, 3.50}, {0.20, 3.65}, {0.40, 3.75}, {0.60, 3.85}, {0.80, 4.00}, {1.00, 4.20}};
constexpr int kPoints = static_cast<int>(sizeof kCurve / sizeof kCurve[0]);

}  // namespace

double cell_open_circuit_v(double soc) {
    soc = std::clamp(soc, 0.0, 1.0);
    for (int i = 1; i < kPoints; ++i) {
        if (soc <= kCurve[i].soc) {
            const double f = (soc - kCurve[i - 1].soc) / (kCurve[i].soc - kCurve[i - 1].soc);
            return kCurve[i - 1].volt + f * (kCurve[i].volt - kCurve[i - 1].volt);
        }
    }
    return kCurve[kPoints - 1].volt;
}

double cell_energy_j(double soc, double capacity_ah) {
    soc = std::clamp(soc, 0.0, 1.0);
    // The trapezoids under the curve up to soc: exact for a piecewise-linear curve.
    double volt_soc = 0.0;
    for (int i = 1; i < kPoints && kCurve[i - 1].soc < soc; ++i) {
        const double hi = std::min(soc, kCurve[i].soc);
        volt_soc += 0.5 * (kCurve[i - 1].volt + cell_open_circuit_v(hi)) * (hi - kCurve[i - 1].soc);
    }
    return volt_soc * capacity_ah * 3600.0;
}

BatteryModel::BatteryModel(const BatteryConfig& config)
    : config_(config), soc_(std::clamp(config.initial_charge, 0.0, 1.0)),
      induced_w_per_n15_(1.0 / std::sqrt(2.0 * config.air_density_kg_m3 * kPi * config.rotor_radius_m *
                                         config.rotor_radius_m)),
      full_energy_j_(config.cells * cell_energy_j(1.0, config.capacity_ah)) {
    const double e = config_.cells * cell_open_circuit_v(soc_);
    settle(config_.avionics_a * e, e);
    lowest_v_ = voltage_v_;
}

double BatteryModel::electrical_power_w(const double (&thrust)[4]) const {
    double induced = 0.0;
    for (double t : thrust) {
        const double n = std::max(0.0, t);
        induced += n * std::sqrt(n);  // T^1.5 without pow, at the physics step's rate
    }
    return induced * induced_w_per_n15_ / std::max(1e-3, config_.efficiency);
}

void BatteryModel::settle(double power_w, double e) {
    const double r = std::max(1e-6, config_.resistance_ohm);
    const double disc = e * e - 4.0 * power_w * r;
    voltage_v_ = disc > 0.0 ? 0.5 * (e + std::sqrt(disc)) : 0.5 * e;
    current_a_ = (e - voltage_v_) / r;
}

bool BatteryModel::step(uint64_t now_us, double dt_s, const double (&thrust)[4], hal::BatterySample& out) {
    const double e = config_.cells * cell_open_circuit_v(soc_);
    const double avionics_w = config_.avionics_a * e;
    settle((cut_off_ ? 0.0 : electrical_power_w(thrust)) + avionics_w, e);
    const double ah = current_a_ * dt_s / 3600.0;
    drawn_ah_ += ah;
    soc_ = std::max(0.0, soc_ - ah / std::max(1e-6, config_.capacity_ah));
    lowest_v_ = std::min(lowest_v_, voltage_v_);
    // Latched: an ESC's low-voltage cut-off does not restart the motors when the sag recovers.
    if (voltage_v_ < config_.cut_off_cell_v * config_.cells) cut_off_ = true;

    if (config_.rate_hz <= 0.0 || now_us < next_sample_us_) return false;
    next_sample_us_ = now_us + static_cast<uint64_t>(1e6 / config_.rate_hz);
    out.timestamp_us = now_us;
    out.voltage_v = static_cast<float>(voltage_v_);
    out.current_a = static_cast<float>(current_a_);
    out.energy_j = static_cast<float>(config_.cells * cell_energy_j(soc_, config_.capacity_ah));
    out.full_energy_j = static_cast<float>(full_energy_j_);
    return true;
}

}  // namespace sim
