#include "firmware/modules/tracking/target_tracker.hpp"

#include "firmware/core/log.hpp"
#include "firmware/modules/tracking/noise_change.hpp"

namespace tracking {

namespace {
const core::ParamDef kParams[] = {
    {"TRK_SIG_PX", core::ParamType::Float, 0.f, 0.f, 10.f, "m/sqrt(s)", "target model noise on north position"},
    {"TRK_SIG_PY", core::ParamType::Float, 0.f, 0.f, 10.f, "m/sqrt(s)", "target model noise on east position"},
    {"TRK_SIG_PZ", core::ParamType::Float, 0.f, 0.f, 10.f, "m/sqrt(s)", "target model noise on down position"},
    {"TRK_SIG_VX", core::ParamType::Float, 0.2f, 0.f, 20.f, "m/s/sqrt(s)", "target model noise on north velocity"},
    {"TRK_SIG_VY", core::ParamType::Float, 0.2f, 0.f, 20.f, "m/s/sqrt(s)", "target model noise on east velocity"},
    {"TRK_SIG_VZ", core::ParamType::Float, 0.1f, 0.f, 20.f, "m/s/sqrt(s)", "target model noise on down velocity"},
    {"TRK_INIT_VAR_P", core::ParamType::Float, 25.f, 0.01f, 1e4f, "m^2", "initial position variance"},
    {"TRK_INIT_VAR_V", core::ParamType::Float, 16.f, 0.01f, 1e4f, "m^2/s^2", "initial velocity variance"},
    {"TRK_LOST_TIME", core::ParamType::Float, 5.f, 0.5f, 60.f, "s", "track lost after this long without a detection"},
};
}  // namespace

TargetTracker::TargetTracker(const core::Topic<msg::TargetPositionNed>& detections,
                             core::Topic<msg::TargetPositionNedFiltered>& estimate, core::ParamRegistry& params,
                             const hal::Clock& clock)
    : detections_(detections), estimate_(estimate), registry_(params), clock_(clock) {}

bool TargetTracker::init() {
    if (!table_.add(registry_, kParams, handles_)) return false;
    refresh_params();
    return true;
}

void TargetTracker::refresh_params() {
    if (!table_.changed()) return;
    TargetFilter::StateVector w;
    for (int i = 0; i < 6; ++i) w(i) = table_.f(handles_[i]);
    if (!configured_) {
        filter_.init(constant_velocity_f(), position_measurement_h(), 1.f / kRateHz, TargetFilter::StateVector::Zero(),
                     TargetFilter::StateVector::Ones(), w);
        noise_ = w;
        configured_ = true;
    } else if (noise_changed<6>(noise_, w, kNoiseTolerance)) {
        filter_.set_system_noise(w);
        noise_ = w;
        DC_LOG_INFO("tracking", "system noise changed: re-discretised");
    }
}

void TargetTracker::initialise_at(const Eigen::Vector3f& position) {
    TargetFilter::StateVector x = TargetFilter::StateVector::Zero();
    x.head<3>() = position;
    filter_.set_state(x);
    TargetFilter::StateVector var;
    var.head<3>().setConstant(table_.f(handles_[6]));
    var.tail<3>().setConstant(table_.f(handles_[7]));
    filter_.set_covariance(var.asDiagonal());
    initialised_ = true;
}

bool TargetTracker::fresh(uint64_t now_us) const {
    if (last_correction_us_ == 0 || now_us < last_correction_us_) return last_correction_us_ != 0;
    return static_cast<float>(now_us - last_correction_us_) * 1e-6f <= table_.f(handles_[8]);
}

void TargetTracker::update() {
    refresh_params();
    if (initialised_) filter_.predict();

    msg::TargetPositionNed det;
    if (detections_.update(det)) {
        const Eigen::Vector3f z(det.position_m[0], det.position_m[1], det.position_m[2]);
        const Eigen::Matrix3f r = Eigen::Map<const Eigen::Matrix<float, 3, 3, Eigen::RowMajor>>(det.covariance_m2);
        if (!z.allFinite() || !r.allFinite()) {
            ++rejected_;
        } else if (!initialised_ || !fresh(det.timestamp_us)) {
            // A coasted track older than TRK_LOST_TIME says nothing any more: start again here.
            initialise_at(z);
            last_correction_us_ = det.timestamp_us;
            ++corrections_;
        } else if (filter_.correct(z, r)) {
            last_correction_us_ = det.timestamp_us;
            ++corrections_;
        } else {
            ++rejected_;
            DC_LOG_WARN("tracking", "detection refused: covariance not positive definite");
        }
    }

    msg::TargetPositionNedFiltered out;
    out.timestamp_us = clock_.now_us();
    const TargetFilter::StateVector x = filter_.state();
    const TargetFilter::StateVector var = filter_.variances();
    for (int i = 0; i < 3; ++i) {
        out.position_m[i] = x(i);
        out.velocity_m_s[i] = x(i + 3);
        out.var_position_m2[i] = initialised_ ? var(i) : 1e6f;
        out.var_velocity_m2_s2[i] = initialised_ ? var(i + 3) : 1e6f;
        out.cov_pos_vel_m2_s[i] = initialised_ ? filter_.covariance()(i, i + 3) : 0.f;
        out.sigma_pos[i] = noise_(i);
        out.sigma_vel[i] = noise_(i + 3);
    }
    out.last_correction_us = last_correction_us_;
    out.corrections = corrections_;
    out.rejected = rejected_;
    out.initialised = initialised_;
    out.valid = initialised_ && fresh(out.timestamp_us);
    estimate_.publish(out);
}

}  // namespace tracking
