#pragma once
#include <Eigen/Core>

#include "firmware/modules/tracking/turn_model.hpp"

namespace tracking {

// A track as the tracker publishes it: per axis the position/velocity block of the covariance
// (the axes are uncoupled in the constant-velocity model as long as the detections' covariance
// is nearly diagonal, so three 2x2 blocks say what the follower needs) and the model's noise.
struct TrackState {
    Eigen::Vector3f position = Eigen::Vector3f::Zero();
    Eigen::Vector3f velocity = Eigen::Vector3f::Zero();
    Eigen::Vector3f var_position = Eigen::Vector3f::Constant(1e6f);
    Eigen::Vector3f var_velocity = Eigen::Vector3f::Constant(1e6f);
    Eigen::Vector3f cov_position_velocity = Eigen::Vector3f::Zero();
    Eigen::Vector3f sigma_position = Eigen::Vector3f::Zero();  // m/sqrt(s), TRK_SIG_P*
    Eigen::Vector3f sigma_velocity = Eigen::Vector3f::Zero();  // m/s/sqrt(s), TRK_SIG_V*
    float turn_rate = 0.f;                                     // rad/s, zero for the constant-velocity model
    float var_turn_rate = 0.f;                                 // (rad/s)^2
};

// Where the bed will be tau_s after the estimate, and how sure that is: the constant-velocity
// model's transition Phi = [1 tau; 0 1] and its exact noise integral, closed form per axis
// (Q_pp = sp^2 tau + sv^2 tau^3/3, Q_pv = sv^2 tau^2/2, Q_vv = sv^2 tau). The same numbers the
// filter's Van Loan discretisation gives for a step of tau, without touching the filter, so a
// reader (the follower) can ask about any instant. A negative tau looks back along the model.
// With a turn rate the mean follows the turn model's arc (and the velocity turns with it); the
// turn rate's own uncertainty adds, to first order, (|v| t^2/2)^2 var_w across the path to each
// horizontal position variance and (|v| t)^2 var_w to each velocity variance.
inline TrackState predict_track(const TrackState& s, float tau_s) {
    TrackState out = s;
    const float t = tau_s;
    const float at = t < 0.f ? -t : t;  // noise accumulates whichever way the model is run
    const Eigen::Vector3f qv = s.sigma_velocity.cwiseProduct(s.sigma_velocity);
    const Eigen::Vector3f qp = s.sigma_position.cwiseProduct(s.sigma_position);
    TurnVector x;
    x << s.position, s.velocity, s.turn_rate;
    const TurnVector xt = turn_transition(x, t);
    out.position = xt.head<3>();
    out.velocity = xt.segment<3>(3);
    out.var_position = s.var_position + 2.f * t * s.cov_position_velocity + t * t * s.var_velocity + qp * at +
                       qv * (at * at * at / 3.f);
    out.cov_position_velocity = s.cov_position_velocity + t * s.var_velocity + qv * (t * at / 2.f);
    out.var_velocity = s.var_velocity + qv * at;
    const float speed = s.velocity.head<2>().norm();
    const float across_p = 0.5f * speed * t * t;
    const float across_v = speed * at;
    out.var_position.head<2>().array() += across_p * across_p * s.var_turn_rate;
    out.var_velocity.head<2>().array() += across_v * across_v * s.var_turn_rate;
    return out;
}

}  // namespace tracking
