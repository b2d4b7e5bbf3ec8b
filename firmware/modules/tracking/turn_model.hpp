#pragma once
#include <Eigen/Core>

namespace tracking {

// A road vehicle's motion: the coordinated-turn model (constant speed and turn rate in the
// horizontal plane, constant climb), state (pn, pe, pd, vn, ve, vd, omega). The velocity turns at
// omega about the down axis, so a car on a bend keeps its speed and the model keeps the curve;
// omega = 0 is the course's constant-velocity model exactly. Nonlinear in omega, so the filter
// is an extended one: the mean moves by the closed-form transition, the covariance by its
// Jacobian, both for any step, so the tracker can run its filter at a delayed horizon and its
// readers can ask about any instant.
constexpr int kTurnStates = 7;
using TurnVector = Eigen::Matrix<float, kTurnStates, 1>;
using TurnMatrix = Eigen::Matrix<float, kTurnStates, kTurnStates>;

// The model's noise: white acceleration per axis (m/s/sqrt(s)), white position noise per axis
// (m/sqrt(s)) and a random walk of the turn rate (rad/s/sqrt(s)).
struct TurnNoise {
    Eigen::Vector3f sigma_position = Eigen::Vector3f::Zero();
    Eigen::Vector3f sigma_velocity = Eigen::Vector3f::Zero();
    float sigma_turn_rate = 0.f;
};

// The state tau_s later (tau may be negative: back along the same curve).
TurnVector turn_transition(const TurnVector& x, float tau_s);

// d(turn_transition)/dx at x.
TurnMatrix turn_jacobian(const TurnVector& x, float tau_s);

// The process noise of a step of tau_s: per axis the constant-velocity integral
// (Q_pp = sp^2 t + sv^2 t^3/3, Q_pv = sv^2 t^2/2, Q_vv = sv^2 t), and sw^2 t on the turn rate.
// The acceleration noise is added in the north/east axes, not along and across the path: the
// parameters are per NED axis, as the constant-velocity model's are.
TurnMatrix turn_process_noise(const TurnNoise& noise, float tau_s);

// The uncertainty a manoeuvre adds, for a track a detection has just contradicted: the road's
// curvature changed (a figure-eight's crossing flips the turn; a bend begins or ends) some time
// in the tau_s since the last correction, and the model, sure of its turn rate, coasted on the
// old curve. An unknown horizontal acceleration of sigma_a held over tau (p += a tau^2/2,
// v += a tau: Q_pp = sa^2 tau^4/4, Q_pv = sa^2 tau^3/2, Q_vv = sa^2 tau^2 per horizontal axis)
// plus a jump of the turn rate at the interval's start by what that acceleration means at the
// track's speed (sigma sa / |v|, the speed floored at 1 m/s so a parked truck does not get an
// infinite one) with the turn it has put into the velocity and position since.
TurnMatrix manoeuvre_noise(const TurnVector& x, float sigma_a, float tau_s);

// The horizontal acceleration the model implies: omega x v (centripetal, towards the bend's
// centre).
inline Eigen::Vector3f turn_acceleration(const Eigen::Vector3f& velocity, float turn_rate) {
    return Eigen::Vector3f(-turn_rate * velocity.y(), turn_rate * velocity.x(), 0.f);
}
inline Eigen::Vector3f turn_acceleration(const TurnVector& x) {
    return turn_acceleration(Eigen::Vector3f(x(3), x(4), x(5)), x(6));
}

}  // namespace tracking
