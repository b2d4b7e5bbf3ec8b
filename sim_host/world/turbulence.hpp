#pragma once
#include <array>

#include "sim_host/world/frames.hpp"
#include "sim_host/world/rng.hpp"

namespace sim {

// The low-altitude Dryden model of MIL-F-8785C / MIL-HDBK-1797 (below 1000 ft): intensities and
// length scales from the height and the wind speed at 20 ft (6.1 m), in the mean wind's axes
// (u along it, v across it, w vertical).
struct DrydenScales {
    double sigma_u_m_s = 0, sigma_v_m_s = 0, sigma_w_m_s = 0;
    double length_u_m = 0, length_v_m = 0, length_w_m = 0;
};

// Heights below 10 ft are taken as 10 ft (the length scale L_w = h would vanish on the ground),
// above 1000 ft as 1000 ft (the low-altitude form's ceiling).
DrydenScales dryden_low_altitude(double height_m, double wind_20ft_m_s);

// The three gust components as shaping filters on white noise, discretised exactly for the
// step: u first order, H_u = 1 / (1 + T s), with T = L_u / V; v and w second order,
// H = (1 + sqrt(3) T s) / (1 + T s)^2. Each filter's states are kept at unit variance and the
// output scaled by the sigma of the moment, so a change of height or airspeed (which moves T
// and sigma) never leaves a transient in the variance. V is the airspeed that carries the frozen
// turbulence field past the airframe (Taylor), never below kMinAirspeed: a vehicle hovering in
// still mean air still sees gusts change.
class DrydenTurbulence {
public:
    static constexpr double kMinAirspeed = 1.0;  // m/s

    DrydenTurbulence(double wind_20ft_m_s, Rng& rng) : w20_(wind_20ft_m_s), rng_(rng) {}

    // Advances by dt at a height above the ground and an airspeed; the gust (u, v, w) in m/s.
    // Five normal draws per call.
    Vec3 step(double dt, double height_m, double airspeed_m_s);

    // The gust in NED: u along where the mean wind blows to (north when there is none), v to its
    // right, w down.
    static Vec3 to_ned(const Vec3& gust_uvw, const Vec3& mean_wind_ned);

private:
    // One second-order filter; x[0] is its first lag, x[1] the second, both unit variance.
    double step_second_order(std::array<double, 2>& x, double a);

    double w20_;
    Rng& rng_;
    double u_ = 0;
    std::array<double, 2> v_{};
    std::array<double, 2> w_{};
    bool started_ = false;
};

}  // namespace sim
