#include "firmware/modules/estimator/nav_estimator.hpp"

#include <cmath>

namespace estimator {

namespace {

void store_block(const NavFilter::Matrix& P, int i, float out[6]) {
    out[0] = P(i, i);
    out[1] = P(i, i + 1);
    out[2] = P(i, i + 2);
    out[3] = P(i + 1, i + 1);
    out[4] = P(i + 1, i + 2);
    out[5] = P(i + 2, i + 2);
}

void store_diag(const NavFilter::Matrix& P, int i, float out[3]) {
    for (int k = 0; k < 3; ++k) out[k] = P(i + k, i + k);
}

float mean_nis(const NavEstimator::Group& g) {
    return g.fused > 0 ? g.nis_sum / static_cast<float>(g.fused) : 0.f;
}

void store_vec(const Eigen::Vector3f& v, float out[3]) {
    for (int k = 0; k < 3; ++k) out[k] = v(k);
}

// Roll and pitch from a specific force at rest, yaw zero: at rest f = R^T (0, 0, -g), so "down"
// seen in the body is d = -f/|f| = (-sin(pitch), sin(roll) cos(pitch), cos(roll) cos(pitch)).
Eigen::Quaternionf tilt_from_accel(const Eigen::Vector3f& f) {
    const Eigen::Vector3f d = -f.normalized();
    const float roll = std::atan2(d.y(), d.z());
    const float pitch = std::asin(std::fmax(-1.f, std::fmin(1.f, -d.x())));
    return (Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitY()) * Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitX()))
        .normalized();
}

}  // namespace

void NavEstimator::configure(const NavEstimatorConfig& c) {
    config_ = c;
    filter_.configure(c.filter);
    delay_us_ = static_cast<uint64_t>(std::floor(std::fmax(0.f, c.fix_delay_s) * 1e6f + 0.5f));
}

void NavEstimator::add_fix(const FixMeasurement& m) { fixes_.push(m); }

void NavEstimator::add_mag(const MagMeasurement& m) {
    if (config_.use_mag) mags_.push(m);
}

uint8_t NavEstimator::count_lost(float dt) {
    // The period follows the intervals that look like one period (a slow average, so a jittery
    // clock moves it little); an interval past 1.5 periods lost the samples between.
    if (imu_period_s_ <= 0.f) {
        imu_period_s_ = dt;
        return 0;
    }
    if (dt < 1.5f * imu_period_s_) {
        imu_period_s_ += 0.05f * (dt - imu_period_s_);
        return 0;
    }
    const float n = std::floor(dt / imu_period_s_ + 0.5f) - 1.f;
    const uint8_t lost = n >= 255.f ? 255 : (n >= 1.f ? static_cast<uint8_t>(n) : 1);
    imu_lost_ += lost;
    return lost;
}

void NavEstimator::add_imu(uint64_t time_us, const Eigen::Vector3f& gyro, const Eigen::Vector3f& accel, float dt) {
    const uint8_t lost = count_lost(dt);
    if (!tilt_aligned_) {
        align(accel, dt, time_us);
        return;
    }
    ImuDelta d;
    d.time_us = time_us;
    d.dt = dt;
    d.delta_angle = gyro * dt;
    d.delta_velocity = accel * dt;
    d.clipped = accel.cwiseAbs().maxCoeff() >= config_.accel_clip_m_s2;
    if (d.clipped) ++clipped_;
    d.lost = lost;
    d.near_surface = near_surface_;
    imu_.push(d);
    if (advance_horizon(time_us)) {
        repredict_output();
    } else {
        propagate(output_, d);
    }
    if (!mag_used_ && !yaw_aligned_) {
        // Without a heading reference, yaw becomes observable through the fix's velocity once
        // the vehicle accelerates horizontally; it counts as aligned when its variance says so.
        const float sd = config_.yaw_aligned_sd;
        yaw_aligned_ = filter_.covariance()(NavFilter::kAtt + 2, NavFilter::kAtt + 2) < sd * sd;
    }
    const NavState& h = filter_.state();
    rates_ = gyro - h.gyro_bias;
    accel_ned_ = output_.q * (accel - h.accel_bias) + Eigen::Vector3f(0.f, 0.f, kGravity);
}

void NavEstimator::align(const Eigen::Vector3f& accel, float dt, uint64_t time_us) {
    accel_sum_ += accel;
    ++align_samples_;
    align_elapsed_ += dt;
    output_.q = tilt_from_accel(accel_sum_);
    output_.time_us = time_us;
    rates_.setZero();
    accel_ned_.setZero();
    if (align_elapsed_ < config_.align_time_s) return;
    NavState s;
    s.time_us = time_us;
    s.q = output_.q;
    filter_.reset(s, 0.f, false);
    // The newest magnetometer sample, if any arrived during alignment, gives the heading, unless
    // it is disturbed (then the first clean one after alignment does).
    if (!mags_.empty() && mag_disturbed(mags_.back().field)) {
        ++mag_disturbed_;
        mag_disturbed_now_ = true;
        mags_.clear();
    }
    // (A clean sample here needs no hold: the vehicle is at rest, where it will take off.)
    if (!mags_.empty()) {
        const float r = config_.heading_noise_rad * config_.heading_noise_rad;
        filter_.reset_yaw(filter_.heading_innovation(mags_.back().field, config_.declination_rad), r);
        mags_.clear();
        yaw_aligned_ = mag_used_ = true;
    }
    output_ = filter_.state();
    imu_.clear();
    tilt_aligned_ = true;
}

bool NavEstimator::advance_horizon(uint64_t newest_us) {
    const uint64_t horizon_us = newest_us > delay_us_ ? newest_us - delay_us_ : 0;
    bool changed = false;
    // A full history means the delay is longer than it holds: the horizon is as late as it can be.
    while (!imu_.empty() && (imu_.front().time_us <= horizon_us || imu_.full())) {
        horizon_imu_ = imu_.front();
        filter_.predict(horizon_imu_);
        imu_.pop();
        const uint64_t t = filter_.state().time_us;
        while (!fixes_.empty() && fixes_.front().time_us <= t) {
            fuse_fix(fixes_.front());
            fixes_.pop();
            changed = true;
        }
        while (!mags_.empty() && mags_.front().time_us <= t) {
            fuse_mag(mags_.front());
            mags_.pop();
            changed = true;
        }
    }
    return changed;
}

void NavEstimator::repredict_output() {
    output_ = filter_.state();
    for (size_t i = 0; i < imu_.size(); ++i) propagate(output_, imu_[i]);
}

void NavEstimator::fuse_fix(const FixMeasurement& m) {
    const float pos_sd = std::fmax(m.position_sd, config_.pos_noise_m);
    const float vel_sd = std::fmax(m.velocity_sd, config_.vel_noise_m_s);
    if (!have_fix_) {
        // The first fix places the vehicle; there is nothing yet to gate it against.
        filter_.reset_position(m.position, pos_sd * pos_sd);
        if (m.has_velocity) filter_.reset_velocity(m.velocity, vel_sd * vel_sd);
        have_fix_ = true;
        return;
    }
    // The fix was measured up to one IMU interval before the horizon state it is fused with (the
    // sensors are not sampled in step): brought forward by the estimated rates over that gap,
    // which at 4 m/s and 3 m/s^2 is 8 mm and 6 mm/s in 2 ms, a bias as large as the estimate's
    // own uncertainty.
    const float gap = measurement_gap_s(m.time_us);
    const NavState& h = filter_.state();
    fuse_group(pos_, false, m.position + h.velocity * gap, pos_sd * pos_sd, m.time_us);
    if (m.has_velocity) fuse_group(vel_, true, m.velocity + horizon_accel_ned() * gap, vel_sd * vel_sd, m.time_us);
}

void NavEstimator::fuse_group(Group& g, bool velocity, const Eigen::Vector3f& z, float r, uint64_t time_us) {
    // The three axes pass or fail the gate together (tested on the covariance before any of
    // them is fused), so a jump is rejected whole rather than half-fused.
    filter_.flush_covariance();
    const int base = velocity ? NavFilter::kVel : NavFilter::kPos;
    const Eigen::Vector3f& x = velocity ? filter_.state().velocity : filter_.state().position;
    const float gate = velocity ? config_.vel_gate : config_.pos_gate;
    g.innovation = z - x;
    g.test_ratio = 0.f;
    g.nis = 0.f;
    for (int k = 0; k < 3; ++k) {
        const float s = filter_.covariance()(base + k, base + k) + r;
        const float y2 = g.innovation(k) * g.innovation(k);
        g.nis += y2 / s;
        g.test_ratio = std::fmax(g.test_ratio, y2 / (gate * gate * s));
    }
    if (g.test_ratio > 1.f) {
        if (reject(g, time_us)) (filter_.*(velocity ? &NavFilter::reset_velocity : &NavFilter::reset_position))(z, r);
        return;
    }
    const auto fuse_axis = velocity ? &NavFilter::fuse_velocity : &NavFilter::fuse_position;
    for (int k = 0; k < 3; ++k) (filter_.*fuse_axis)(k, z(k), r, 0.f);
    ++g.fused;
    g.nis_sum += g.nis;
    g.rejecting = false;
}

float NavEstimator::measurement_gap_s(uint64_t time_us) const {
    // Only within the interval that ends at the horizon: a measurement older than that came too
    // late for the horizon (EST_FIX_DELAY shorter than its delay) and is fused as it is.
    const uint64_t t = filter_.state().time_us;
    if (!(t > time_us)) return 0.f;
    const float gap = static_cast<float>(t - time_us) * 1e-6f;
    return gap <= horizon_imu_.dt ? gap : 0.f;
}

Eigen::Vector3f NavEstimator::horizon_accel_ned() const {
    const NavState& h = filter_.state();
    if (!(horizon_imu_.dt > 0.f)) return Eigen::Vector3f::Zero();
    return h.q * (horizon_imu_.delta_velocity / horizon_imu_.dt - h.accel_bias) + Eigen::Vector3f(0.f, 0.f, kGravity);
}

bool NavEstimator::mag_disturbed(const Eigen::Vector3f& field_body) const {
    if (!(config_.mag_strength_tol_gauss > 0.f)) return false;
    const Eigen::Vector3f m = filter_.state().q * field_body;
    const float strength = m.norm();
    const float inclination = std::atan2(m.z(), std::hypot(m.x(), m.y()));
    return std::fabs(strength - config_.mag_strength_gauss) > config_.mag_strength_tol_gauss ||
           std::fabs(inclination - config_.mag_inclination_rad) > config_.mag_inclination_tol_rad;
}

void NavEstimator::fuse_mag(const MagMeasurement& m) {
    const float r = config_.heading_noise_rad * config_.heading_noise_rad;
    // A disturbed field is neither fused nor counted against the heading's gate (it would end in
    // a reset to the disturbed heading); the gyros carry the yaw meanwhile.
    mag_disturbed_now_ = mag_disturbed(m.field);
    if (mag_disturbed_now_) {
        ++mag_disturbed_;
        mag_clean_started_ = false;
        return;
    }
    if (!mag_clean_started_) {
        mag_clean_started_ = true;
        mag_clean_since_us_ = m.time_us;
    }
    if (!mag_used_ && m.time_us - mag_clean_since_us_ < static_cast<uint64_t>(config_.mag_clean_time_s * 1e6f)) return;
    // Measured up to one IMU interval before the horizon: the field as the body sees it at the
    // horizon has turned back by the body's rotation over that gap.
    const NavState& h = filter_.state();
    const float gap = measurement_gap_s(m.time_us);
    Eigen::Vector3f field = m.field;
    if (gap > 0.f && horizon_imu_.dt > 0.f) {
        const Eigen::Vector3f rate = horizon_imu_.delta_angle / horizon_imu_.dt - h.gyro_bias;
        field = rotation_vector_to_quaternion(-rate * gap) * m.field;
    }
    if (!mag_used_) {
        // The first heading reference after alignment without one: take its heading outright.
        filter_.reset_yaw(filter_.heading_innovation(field, config_.declination_rad), r);
        yaw_aligned_ = mag_used_ = true;
        return;
    }
    const FusionResult res = filter_.fuse_heading(field, config_.declination_rad, r, config_.heading_gate);
    if (!(res.variance > 0.f)) return;  // field vertical or unusable: nothing measured
    hdg_.innovation.setZero();
    hdg_.innovation.x() = res.innovation;
    hdg_.test_ratio = res.test_ratio;
    hdg_.nis = res.innovation * res.innovation / res.variance;
    if (res.fused) {
        ++hdg_.fused;
        hdg_.nis_sum += hdg_.nis;
        hdg_.rejecting = false;
        return;
    }
    if (reject(hdg_, m.time_us)) filter_.reset_yaw(res.innovation, r);
}

bool NavEstimator::reject(Group& g, uint64_t time_us) const {
    ++g.rejected;
    if (!g.rejecting) g.rejecting_since_us = time_us;
    g.rejecting = true;
    if (time_us - g.rejecting_since_us < static_cast<uint64_t>(config_.reset_timeout_s * 1e6f)) return false;
    ++g.resets;
    g.rejecting = false;
    return true;
}

void NavEstimator::fill_status(msg::EstimatorStatus& s) const {
    const NavState& h = filter_.state();
    const NavFilter::Matrix& P = filter_.covariance();
    s.horizon_time_us = h.time_us;
    s.horizon_q[0] = h.q.w();
    s.horizon_q[1] = h.q.x();
    s.horizon_q[2] = h.q.y();
    s.horizon_q[3] = h.q.z();
    store_vec(h.velocity, s.horizon_velocity_m_s);
    store_vec(h.position, s.horizon_position_m);
    store_block(P, NavFilter::kAtt, s.cov_attitude);
    store_block(P, NavFilter::kVel, s.cov_velocity);
    store_block(P, NavFilter::kPos, s.cov_position);
    store_diag(P, NavFilter::kGyroBias, s.var_gyro_bias);
    store_diag(P, NavFilter::kAccelBias, s.var_accel_bias);
    store_vec(h.gyro_bias, s.gyro_bias_rad_s);
    store_vec(h.accel_bias, s.accel_bias_m_s2);
    store_vec(pos_.innovation, s.innov_position_m);
    store_vec(vel_.innovation, s.innov_velocity_m_s);
    s.innov_heading_rad = hdg_.innovation.x();
    s.test_ratio_position = pos_.test_ratio;
    s.test_ratio_velocity = vel_.test_ratio;
    s.test_ratio_heading = hdg_.test_ratio;
    s.nis_position = pos_.nis;
    s.nis_velocity = vel_.nis;
    s.nis_heading = hdg_.nis;
    s.nis_position_mean = mean_nis(pos_);
    s.nis_velocity_mean = mean_nis(vel_);
    s.nis_heading_mean = mean_nis(hdg_);
    s.accel_clipped = clipped_;
    s.imu_lost = imu_lost_;
    s.mag_disturbed = mag_disturbed_;
    s.mag_disturbed_now = mag_disturbed_now_;
    s.fused_position = pos_.fused;
    s.fused_velocity = vel_.fused;
    s.fused_heading = hdg_.fused;
    s.rejected_position = pos_.rejected;
    s.rejected_velocity = vel_.rejected;
    s.rejected_heading = hdg_.rejected;
    s.resets_position = pos_.resets;
    s.resets_velocity = vel_.resets;
    s.resets_heading = hdg_.resets;
    s.tilt_aligned = tilt_aligned_;
    s.yaw_aligned = yaw_aligned_;
    s.mag_used = mag_used_;
    s.healthy = tilt_aligned_ && yaw_aligned_ && have_fix_ && !pos_.rejecting && !vel_.rejecting;
}

}  // namespace estimator
