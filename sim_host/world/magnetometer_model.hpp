#pragma once
#include <cstdint>

#include "hal/magnetometer.hpp"
#include "sim_host/world/fault_window.hpp"
#include "sim_host/world/frames.hpp"
#include "sim_host/world/rng.hpp"
#include "sim_host/world/schedule.hpp"
#include "sim_host/world/profiled.hpp"

namespace sim {

struct MagnetometerConfig {
    double rate_hz = 50.0;
    double strength_gauss = 0.5;    // total intensity of the Earth's field
    double declination_deg = 3.0;   // east of true north
    double inclination_deg = 60.0;  // below the horizontal (northern hemisphere: positive)
    double noise_gauss = 0.003;     // white noise per axis and sample, standard deviation
    // Hard iron: the airframe's own constant field, fixed in the body. Given rather than drawn,
    // so that a seed's random sequence does not depend on whether the magnetometer is modelled.
    Vec3 bias_gauss = Vec3(0.02, -0.01, 0.015);
    // A field near the ground (steel in a slab, cables): horizontal, towards disturbance_azimuth
    // (from north), full strength on the ground, fading linearly to nothing at disturbance_height.
    double disturbance_gauss = 0.0;  // 0 = off
    double disturbance_height_m = 1.0;
    double disturbance_azimuth_deg = 90.0;
    // A disturbance in time (a motor's current, a passing vehicle, a power line overhead): a
    // horizontal field of event_gauss towards event_azimuth_deg while the window lasts, wherever
    // the vehicle is. Off by default; it draws nothing.
    FaultWindow event;
    double event_gauss = 0.3;
    double event_azimuth_deg = 90.0;
};

// The Earth's field in NED, as the declination and inclination place it.
Vec3 earth_field_ned(const MagnetometerConfig& config);
// The near-ground disturbance in NED at a height above the ground (zero at and above its height).
Vec3 ground_disturbance_ned(const MagnetometerConfig& config, double height_m);
// The timed disturbance in NED at a time (zero outside its window).
Vec3 event_disturbance_ned(const MagnetometerConfig& config, double t_s);

// A three-axis magnetometer in body FRD: (Earth field + disturbance) seen through the true
// attitude, plus the hard-iron offset and white noise. Sampled, not averaged: a magnetometer's
// own bandwidth is far above the vehicle's rotation rates.
class MagnetometerModel {
public:
    MagnetometerModel(const MagnetometerConfig& config, Rng& rng);

    // Called once per physics step; r_ned_frd is the attitude, height_m the height of the
    // vehicle above the ground under it. True when a sample was produced.
    SIM_PROFILED bool step(uint64_t now_us, const Mat3& r_ned_frd, double height_m, hal::MagSample& out);

    // The noise-free reading for an attitude and height, outside any timed disturbance.
    Vec3 ideal(const Mat3& r_ned_frd, double height_m) const;
    // ... and at a time (what step() adds noise to).
    Vec3 ideal(const Mat3& r_ned_frd, double height_m, double t_s) const;

private:
    MagnetometerConfig config_;
    Rng& rng_;
    Schedule schedule_;
    Vec3 earth_ned_;
};

}  // namespace sim
