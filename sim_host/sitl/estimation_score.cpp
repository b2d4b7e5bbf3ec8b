#include "sim_host/sitl/estimation_score.hpp"

#include "sim_host/sitl/estimation_math.hpp"

namespace sitl {

void EstimationScore::Stat::add(double v) {
    sq_sum += v * v;
    v = std::fabs(v);
    if (!(max >= v)) max = v;  // also replaces the initial NaN
    ++n;
}

TruthSample EstimationScore::truth_at(uint64_t time_us, const TruthSample& now) const {
    TruthSample t;
    return history_.at(time_us, t) ? t : now;
}

void EstimationScore::observe(const TruthSample& now, const NavigationEstimate& est, const HorizonEstimate* horizon) {
    history_.push(now);
    last_ = EstimationErrors{};
    // The attitude and the position are mostly of the same instant: its truth is looked up once.
    TruthSample at_attitude;
    if (est.attitude_valid) {
        at_attitude = truth_at(est.attitude_time_us, now);
        const Eigen::Vector3d d = attitude_error_ned(at_attitude.attitude, est.attitude);
        last_.tilt_rad = tilt_error(d);
        last_.yaw_rad = d.z();
        tilt_.add(last_.tilt_rad);
        yaw_.add(last_.yaw_rad);
    }
    if (est.position_valid) {
        const TruthSample t = est.attitude_valid && est.attitude_time_us == est.position_time_us
                                ? at_attitude
                                : truth_at(est.position_time_us, now);
        last_.position_m = (t.position_ned - est.position_ned).norm();
        last_.velocity_m_s = (t.velocity_ned - est.velocity_ned).norm();
        position_.add(last_.position_m);
        velocity_.add(last_.velocity_m_s);
    }
    TruthSample t;
    // A horizon older than the history (or not yet reached) has no truth to compare with: skipped.
    if (horizon && history_.at(horizon->time_us, t)) {
        double v = 0;
        if (nees3(attitude_error_ned(t.attitude, horizon->attitude), horizon->cov_attitude, v)) {
            last_.nees_attitude = v;
            nees_attitude_.sum += v;
            ++nees_attitude_.n;
        }
        if (nees3(t.velocity_ned - horizon->velocity_ned, horizon->cov_velocity, v)) {
            last_.nees_velocity = v;
            nees_velocity_.sum += v;
            ++nees_velocity_.n;
        }
        if (nees3(t.position_ned - horizon->position_ned, horizon->cov_position, v)) {
            last_.nees_position = v;
            nees_position_.sum += v;
            ++nees_position_.n;
        }
    }
}

void EstimationScore::fill(RunResult& r) const {
    r.est_tilt_rms_rad = tilt_.rms();
    r.est_tilt_max_rad = tilt_.max;
    r.est_yaw_rms_rad = yaw_.rms();
    r.est_yaw_max_rad = yaw_.max;
    r.est_pos_rms_m = position_.rms();
    r.est_pos_max_m = position_.max;
    r.est_vel_rms_m_s = velocity_.rms();
    r.est_vel_max_m_s = velocity_.max;
    r.nees_attitude_mean = nees_attitude_.mean();
    r.nees_velocity_mean = nees_velocity_.mean();
    r.nees_position_mean = nees_position_.mean();
    r.nees_attitude_samples = nees_attitude_.n;
    r.nees_velocity_samples = nees_velocity_.n;
    r.nees_position_samples = nees_position_.n;
}

}  // namespace sitl
