#include "sim_host/sitl/estimation_math.hpp"

#include <cmath>

#include <Eigen/Cholesky>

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
    Eigen::LLT<Eigen::Matrix3d> llt(P);
    if (llt.info() != Eigen::Success) return false;
    // e^T P^-1 e = |L^-1 e|^2 with P = L L^T: no explicit inverse.
    const Eigen::Vector3d w = llt.matrixL().solve(e);
    nees = w.squaredNorm();
    return true;
}

}  // namespace sitl
