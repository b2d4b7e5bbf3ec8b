#include "sim_host/sitl/estimate_input.hpp"

#include "sim_host/sitl/estimation_math.hpp"

namespace sitl {
namespace {

Eigen::Quaterniond quaternion(const float q[4]) {
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);  // w, x, y, z
}

Eigen::Vector3d vec(const float v[3]) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace

NavigationEstimate navigation_estimate(const modules::FlightTopics& topics) {
    NavigationEstimate e;
    if (topics.vehicle_attitude.generation() > 0) {
        const msg::VehicleAttitude& att = topics.vehicle_attitude.latest();
        e.attitude_valid = true;
        e.attitude_time_us = att.timestamp_us;
        e.attitude = quaternion(att.q);
    }
    const msg::VehicleLocalPosition& lp = topics.vehicle_local_position.latest();
    if (topics.vehicle_local_position.generation() > 0 && lp.valid) {
        e.position_valid = true;
        e.position_time_us = lp.timestamp_us;
        e.position_ned = vec(lp.position_m);
        e.velocity_ned = vec(lp.velocity_m_s);
    }
    return e;
}

HorizonEstimate horizon_estimate(const msg::EstimatorStatus& s) {
    HorizonEstimate h;
    h.time_us = s.horizon_time_us;
    h.attitude = quaternion(s.horizon_q);
    h.velocity_ned = vec(s.horizon_velocity_m_s);
    h.position_ned = vec(s.horizon_position_m);
    h.cov_attitude = symmetric_from_upper(s.cov_attitude);
    h.cov_velocity = symmetric_from_upper(s.cov_velocity);
    h.cov_position = symmetric_from_upper(s.cov_position);
    return h;
}

}  // namespace sitl
