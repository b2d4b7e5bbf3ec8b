#include "sim_host/world/magnetometer_model.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
}

Vec3 earth_field_ned(const MagnetometerConfig& c) {
    const double decl = c.declination_deg * kDegToRad;
    const double incl = c.inclination_deg * kDegToRad;
    const double horizontal = c.strength_gauss * std::cos(incl);
    return Vec3(horizontal * std::cos(decl), horizontal * std::sin(decl), c.strength_gauss * std::sin(incl));
}

Vec3 ground_disturbance_ned(const MagnetometerConfig& c, double height_m) {
    if (c.disturbance_gauss == 0.0 || c.disturbance_height_m <= 0.0) return Vec3::Zero();
    // Below the ground (the vehicle's centre is a few cm above it when landed) counts as on it.
    const double fade = 1.0 - std::clamp(height_m / c.disturbance_height_m, 0.0, 1.0);
    const double az = c.disturbance_azimuth_deg * kDegToRad;
    return c.disturbance_gauss * fade * Vec3(std::cos(az), std::sin(az), 0.0);
}

Vec3 event_disturbance_ned(const MagnetometerConfig& c, double t_s) {
    if (!c.event.active(t_s)) return Vec3::Zero();
    const double az = c.event_azimuth_deg * kDegToRad;
    return c.event_gauss * Vec3(std::cos(az), std::sin(az), 0.0);
}

MagnetometerModel::MagnetometerModel(const MagnetometerConfig& config, Rng& rng)
    : config_(config), rng_(rng), schedule_(config.rate_hz), earth_ned_(earth_field_ned(config)) {}

Vec3 MagnetometerModel::ideal(const Mat3& r_ned_frd, double height_m) const {
    return r_ned_frd.transpose() * (earth_ned_ + ground_disturbance_ned(config_, height_m)) + config_.bias_gauss;
}

Vec3 MagnetometerModel::ideal(const Mat3& r_ned_frd, double height_m, double t_s) const {
    Vec3 field_ned = earth_ned_ + ground_disturbance_ned(config_, height_m);
    if (config_.event.planned()) field_ned += event_disturbance_ned(config_, t_s);
    return r_ned_frd.transpose() * field_ned + config_.bias_gauss;
}

bool MagnetometerModel::step(uint64_t now_us, const Mat3& r_ned_frd, double height_m, hal::MagSample& out) {
    if (!schedule_.due(now_us)) return false;
    const Vec3 clean = ideal(r_ned_frd, height_m, static_cast<double>(now_us) * 1e-6);
    out.timestamp_us = now_us;
    // Three draws per sample, always in x, y, z order, whatever the noise level.
    for (int i = 0; i < 3; ++i) out.field_gauss[i] = static_cast<float>(rng_.gaussian(clean[i], config_.noise_gauss));
    return true;
}

}  // namespace sim
