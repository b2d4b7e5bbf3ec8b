#pragma once
#include <Eigen/Core>
#include <cmath>

namespace tracking {

// What the vehicle knows about the cargo bed's height before it has seen the truck well: the
// ground it took off from (the local frame's origin) and the bed's height above the road. A new
// track's state (position and velocity first, any states after them) is given the bed's height
// as one scalar measurement of its down position, pd = -bed_height_m with variance
// bed_var_m2, fused by the Kalman update (x += k (z - x_d), P -= k P_d.,
// k = P_.d / (P_dd + var)), and the vertical velocity is set to zero with variance vz_var (a road
// vehicle on a flat road neither climbs nor sinks); the vertical velocity's correlations are
// cleared. Where the new track's covariance ties its height to its position along the ray (the
// first detection's own), the update moves both, as the ray-plane intersection does. Far from the
// truck, at a low elevation, a ray's height says little and its distance is 10 % uncertain; the
// prior is then the only thing that says where along the ray the bed is. Later detections keep
// correcting the height (the state keeps its process noise), so a wrong prior is unlearned at the
// rate the detections allow. Nothing changes for a non-positive or non-finite variance.
template <int M>
void apply_height_prior(Eigen::Matrix<float, M, 1>& x, Eigen::Matrix<float, M, M>& p, float bed_height_m,
                        float bed_var_m2, float vz_var) {
    static_assert(M >= 6, "position and velocity first");
    if (!(bed_var_m2 > 0.f) || !(vz_var > 0.f) || !std::isfinite(bed_height_m) || !std::isfinite(bed_var_m2) ||
        !std::isfinite(vz_var))
        return;
    // The vertical velocity first: set, not measured, so its ties to the other states go.
    x(5) = 0.f;
    p.row(5).setZero();
    p.col(5).setZero();
    p(5, 5) = vz_var;
    const float s = p(2, 2) + bed_var_m2;
    if (!(s > 0.f)) return;
    const Eigen::Matrix<float, M, 1> k = p.col(2) / s;
    x += k * (-bed_height_m - x(2));
    p -= k * p.row(2);
    p = 0.5f * (p + p.transpose());
}

}  // namespace tracking
