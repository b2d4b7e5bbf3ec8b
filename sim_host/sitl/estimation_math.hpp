#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sitl {

// The rotation vector dtheta, in NED, that takes the estimated attitude to the true one:
// q_true = exp(dtheta) * q_est (both body FRD -> NED). The shorter of the two rotations is taken,
// so every component lies in [-pi, pi]: the D component is the yaw error already wrapped.
Eigen::Vector3d attitude_error_ned(const Eigen::Quaterniond& q_true, const Eigen::Quaterniond& q_est);

// Tilt error: the part of the attitude error about horizontal axes (norm of its N, E components).
inline double tilt_error(const Eigen::Vector3d& dtheta_ned) { return dtheta_ned.head<2>().norm(); }

// A symmetric 3x3 matrix from the six numbers xx, xy, xz, yy, yz, zz (estimator_status's layout).
Eigen::Matrix3d symmetric_from_upper(const float packed[6]);

// Normalised estimation error squared e^T P^-1 e; false (and nees untouched) when P is not
// positive definite or either is not finite, since such a sample says nothing about consistency.
bool nees3(const Eigen::Vector3d& e, const Eigen::Matrix3d& P, double& nees);

}  // namespace sitl
