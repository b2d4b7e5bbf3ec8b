#pragma once
// Frame conventions of the simulator.
//
// The rest of the project speaks local NED (x north, y east, z down; origin at the take-off point)
// and body FRD (x forward, y right, z down). ODE is run in the convention of most robotics
// simulators instead: world ENU (x east, y north, z up, gravity along -z) and body FLU (x forward,
// y left, z up). Every value crossing the boundary goes through the functions below, and nothing
// else in the simulator swaps axes by hand.
#include <array>
#include <cmath>

#include <Eigen/Geometry>
#include <ode/ode.h>

namespace sim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// Swapping the first two axes and negating the third maps ENU to NED and back (self-inverse).
inline Vec3 enu_to_ned(const Vec3& v) { return Vec3(v.y(), v.x(), -v.z()); }
inline Vec3 ned_to_enu(const Vec3& v) { return Vec3(v.y(), v.x(), -v.z()); }
// FLU and FRD differ by a half turn about x (self-inverse).
inline Vec3 flu_to_frd(const Vec3& v) { return Vec3(v.x(), -v.y(), -v.z()); }
inline Vec3 frd_to_flu(const Vec3& v) { return Vec3(v.x(), -v.y(), -v.z()); }

inline Mat3 enu_from_ned_matrix() {
    Mat3 t;
    t << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    return t;
}
inline Mat3 flu_from_frd_matrix() { return Eigen::Vector3d(1, -1, -1).asDiagonal(); }

// Attitude: R_ned_frd (rotates body FRD vectors into NED) from R_enu_flu and back.
inline Mat3 ned_frd_from_enu_flu(const Mat3& r_enu_flu) {
    return enu_from_ned_matrix() * r_enu_flu * flu_from_frd_matrix();
}
inline Mat3 enu_flu_from_ned_frd(const Mat3& r_ned_frd) {
    return enu_from_ned_matrix() * r_ned_frd * flu_from_frd_matrix();
}

// Tait-Bryan z-y'-x'' (yaw, pitch, roll) as used by PX4: R = Rz(yaw) Ry(pitch) Rx(roll).
inline Mat3 rotation_from_euler(double roll, double pitch, double yaw) {
    return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
            Eigen::AngleAxisd(roll, Vec3::UnitX()))
        .toRotationMatrix();
}

// ODE stores rotations as 3x4 row-major matrices and quaternions as (w, x, y, z).
inline Mat3 from_ode_rotation(const dReal* r) {
    Mat3 m;
    m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
    return m;
}
inline void to_ode_rotation(const Mat3& m, dMatrix3 out) {
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) out[row * 4 + col] = m(row, col);
        out[row * 4 + 3] = 0;
    }
}
inline Vec3 from_ode(const dReal* v) { return Vec3(v[0], v[1], v[2]); }

// ODE's rotation of a body (FLU in ENU) that is turned by `yaw` (NED) about the vertical and
// level: what to_ode_rotation(enu_flu_from_ned_frd(rotation_from_euler(0, 0, yaw))) gives, to
// the bit, from the same half-angle products Eigen's quaternion-to-matrix forms, without the
// general products around them (the truck is set so every physics step).
inline std::array<dReal, 12> ode_rotation_of_yaw(double yaw) {
    const double half = 0.5 * yaw;
    const double w = std::cos(half);
    const double z = std::sin(half);
    const double tz = 2 * z;
    const double c = 1 - tz * z;  // cos(yaw)
    const double s = tz * w;      // sin(yaw)
    return {s, -c, 0, 0, c, s, 0, 0, 0, 0, 1, 0};
}

}  // namespace sim
