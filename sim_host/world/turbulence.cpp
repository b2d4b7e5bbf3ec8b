#include "sim_host/world/turbulence.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

namespace {
constexpr double kFoot = 0.3048;
const double kSqrt3 = std::sqrt(3.0);
}  // namespace

DrydenScales dryden_low_altitude(double height_m, double wind_20ft_m_s) {
    const double h_ft = std::clamp(height_m / kFoot, 10.0, 1000.0);
    const double k = 0.177 + 0.000823 * h_ft;
    DrydenScales s;
    s.length_w_m = h_ft * kFoot;
    s.length_u_m = s.length_v_m = h_ft / std::pow(k, 1.2) * kFoot;
    s.sigma_w_m_s = 0.1 * wind_20ft_m_s;
    s.sigma_u_m_s = s.sigma_v_m_s = s.sigma_w_m_s / std::pow(k, 0.4);
    return s;
}

// Two first-order lags of time constant T in cascade, x1' = (n - x1) / T, x2' = (x1 - x2) / T,
// with n white of spectral density 2 T (x1 then has unit variance; x2 has 1/2 and covariance
// 1/2 with x1). Over a step h, with a = h / T, the transition is exp(-a) [[1, 0], [a, 1]] and
// the noise added has the covariance Q, integrated in closed form:
//   q11 = 1 - e^-2a,  q12 = 1/2 - e^-2a (a + 1/2),  q22 = 1/2 - e^-2a (a^2 + a + 1/2),
// written with expm1 so the small-a differences keep their digits. The output
// (sqrt(3) x1 + (1 - sqrt(3)) x2) / sqrt(2) has unit variance and the spectrum of
// (1 + sqrt(3) T s) / (1 + T s)^2.
double DrydenTurbulence::step_second_order(std::array<double, 2>& x, double a) {
    const double decay = std::exp(-a);
    const double em = std::expm1(-2.0 * a);  // e^-2a - 1
    const double q11 = -em;
    const double q12 = -a - em * (a + 0.5);
    const double q22 = -(a * a + a) - em * (a * a + a + 0.5);
    const double l11 = std::sqrt(q11);
    const double l21 = l11 > 0 ? q12 / l11 : 0.0;
    const double l22 = std::sqrt(std::max(0.0, q22 - l21 * l21));
    const double n1 = rng_.gaussian();
    const double n2 = rng_.gaussian();
    const double x1 = decay * x[0] + l11 * n1;
    const double x2 = decay * (a * x[0] + x[1]) + l21 * n1 + l22 * n2;
    x = {x1, x2};
    return (kSqrt3 * x1 + (1.0 - kSqrt3) * x2) / std::sqrt(2.0);
}

Vec3 DrydenTurbulence::step(double dt, double height_m, double airspeed_m_s) {
    if (!started_) {
        // Start in the stationary distribution, not at rest: the first seconds are as gusty as
        // the rest. x2 given x1 is normal with mean x1/2 and variance 1/4.
        started_ = true;
        u_ = rng_.gaussian();
        for (std::array<double, 2>* x : {&v_, &w_}) {
            const double x1 = rng_.gaussian();
            (*x) = {x1, 0.5 * x1 + 0.5 * rng_.gaussian()};
        }
    }
    const DrydenScales s = dryden_low_altitude(height_m, w20_);
    const double speed = std::max(airspeed_m_s, kMinAirspeed);
    const double a_u = dt * speed / s.length_u_m;
    const double decay_u = std::exp(-a_u);
    u_ = decay_u * u_ + std::sqrt(-std::expm1(-2.0 * a_u)) * rng_.gaussian();
    const double v = step_second_order(v_, dt * speed / s.length_v_m);
    const double w = step_second_order(w_, dt * speed / s.length_w_m);
    return Vec3(s.sigma_u_m_s * u_, s.sigma_v_m_s * v, s.sigma_w_m_s * w);
}

Vec3 DrydenTurbulence::to_ned(const Vec3& gust_uvw, const Vec3& mean_wind_ned) {
    const double horizontal = std::hypot(mean_wind_ned.x(), mean_wind_ned.y());
    const Vec3 along = horizontal > 1e-9 ? Vec3(mean_wind_ned.x() / horizontal, mean_wind_ned.y() / horizontal, 0.0)
                                         : Vec3(1.0, 0.0, 0.0);
    const Vec3 across(-along.y(), along.x(), 0.0);  // to the right of along, seen from above (NED)
    return gust_uvw.x() * along + gust_uvw.y() * across + Vec3(0.0, 0.0, gust_uvw.z());
}

}  // namespace sim
