#include "sim_host/sitl/estimation_math.hpp"

#include <cmath>

#include <Eigen/Core>

namespace sitl {

Eigen::Vector3d attitude_error_ned(const Eigen::Quaterniond& q_true, const Eigen::Quaterniond& q_est) {
    // exp(dtheta) = q_true * q_est^-1: the error rotation expressed in the frame both map into.
    Eigen::Quaterniond d = q_true.normalized() * q_est.normalized().conjugate();
    // q and -q are one rotation; w >= 0 picks the rotation angle in [0, pi].
    if (d.w() < 0) d.coeffs() = -d.coeffs();
    const Eigen::Vector3d v = d.vec();
    const double s = v.norm();
    // Near zero, 2 atan2(s, w) / s tends to 2 / w: no division by a vanishing s.
    if (s < 1e-9) return 2.0 * v / d.w();
    return 2.0 * std::atan2(s, d.w()) / s * v;
}

Eigen::Matrix3d symmetric_from_upper(const float p[6]) {
    Eigen::Matrix3d m;
    m << p[0], p[1], p[2],
        p[1], p[3], p[4],
        p[2], p[4], p[5];
    return m;
}

bool nees3(const Eigen::Vector3d& e, const Eigen::Matrix3d& P, double& nees) {
    if (!e.allFinite() || !P.allFinite()) return false;
    // e^T P^-1 e = |L^-1 e|^2 with P = L L^T (Cholesky, from P's lower triangle): no explicit
    // inverse. Written out for 3x3 (the referee scores three states every tick); a pivot that
    // is not positive is a P that is not positive definite.
    const double d0 = P(0, 0);
    if (!(d0 > 0)) return false;
    const double l00 = std::sqrt(d0);
    const double l10 = P(1, 0) / l00;
    const double l20 = P(2, 0) / l00;
    const double d1 = P(1, 1) - l10 * l10;
    if (!(d1 > 0)) return false;
    const double l11 = std::sqrt(d1);
    const double l21 = (P(2, 1) - l20 * l10) / l11;
    const double d2 = P(2, 2) - l20 * l20 - l21 * l21;
    if (!(d2 > 0)) return false;
    const double l22 = std::sqrt(d2);
    const double w0 = e.x() / l00;
    const double w1 = (e.y() - l10 * w0) / l11;
    const double w2 = (e.z() - l20 * w0 - l21 * w1) / l22;
    nees = w0 * w0 + w1 * w1 + w2 * w2;
    return true;
}

}  // namespace sitl
