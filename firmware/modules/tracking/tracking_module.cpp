#include "firmware/modules/tracking/tracking_module.hpp"

#include <cmath>

#include "firmware/core/log.hpp"
#include "firmware/modules/tracking/height_prior.hpp"
#include "firmware/modules/tracking/noise_change.hpp"

namespace tracking {

namespace {
constexpr core::ParamField<TrackingModule::Params> kParams[] = {
    core::param(&TrackingModule::Params::sig_px, "TRK_SIG_PX", 0.f, 0.f, 10.f, "m/sqrt(s)", "target model noise on north position"),
    core::param(&TrackingModule::Params::sig_py, "TRK_SIG_PY", 0.f, 0.f, 10.f, "m/sqrt(s)", "target model noise on east position"),
    core::param(&TrackingModule::Params::sig_pz, "TRK_SIG_PZ", 0.f, 0.f, 10.f, "m/sqrt(s)", "target model noise on down position"),
    core::param(&TrackingModule::Params::sig_vx, "TRK_SIG_VX", 0.2f, 0.f, 20.f, "m/s/sqrt(s)", "target model noise on north velocity"),
    core::param(&TrackingModule::Params::sig_vy, "TRK_SIG_VY", 0.2f, 0.f, 20.f, "m/s/sqrt(s)", "target model noise on east velocity"),
    // A road vehicle's height hardly changes: a small vertical noise lets the track learn the
    // bed's height from its prior (TRK_BED_H) and many rays, and every later ray then meets that
    // plane in the update. 0.1 -> 0.02 took the tracking error near the truck from 0.29 to 0.24 m
    // (median, 10 seeds). 0 (a constant height) took the full mission's all-instants RMS at
    // 4.2 m/s from 1.83 to 1.75 m with TRK_SIG_W 0.01, but target following at 6 m/s then landed
    // 0.20 m from the bed's centre instead of 0.17 (median, 100 seeds).
    core::param(&TrackingModule::Params::sig_vz, "TRK_SIG_VZ", 0.02f, 0.f, 20.f, "m/s/sqrt(s)", "target model noise on down velocity"),
    core::param(&TrackingModule::Params::init_var_p, "TRK_INIT_VAR_P", 25.f, 0.01f, 1e4f, "m^2", "initial position variance"),
    core::param(&TrackingModule::Params::init_var_v, "TRK_INIT_VAR_V", 16.f, 0.01f, 1e4f, "m^2/s^2", "initial velocity variance"),
    core::param(&TrackingModule::Params::lost_time, "TRK_LOST_TIME", 5.f, 0.5f, 60.f, "s", "track lost after this long without a detection"),
    core::param(&TrackingModule::Params::model, "TRK_MODEL", 1.f, 0.f, 1.f, "", "motion model: 0 constant velocity, 1 coordinated turn"),
    // The simulated truck's turn rate between the figure-eight's crossings drifts like a random
    // walk of only 0.003-0.005 rad/s/sqrt(s) (measured at 4.2 m/s), and 0.01 smooths the far
    // track (full mission at 4.2 m/s, all-instants RMS 2.19 -> 1.83 m, 100 seeds), but the
    // landing at 6 m/s needs the quicker curve: following at 6 m/s, touchdown 0.17 -> 0.19 m from
    // the bed's centre (median; p90 0.29 -> 0.36 m). So 0.05 stays.
    core::param(&TrackingModule::Params::sig_w, "TRK_SIG_W", 0.05f, 0.f, 2.f, "rad/s/sqrt(s)", "turn model: noise on the turn rate"),
    // Far from the truck a detection is metres uncertain along its ray (10 % of the distance,
    // and the ray's height hardly helps at 0.05 rad below the horizon), the turn rate's changes
    // cannot be seen, and a turn rate free to wander swung the track with that noise: while the
    // last detection's mean variance is over TRK_FAR_VAR the turn rate takes the quieter
    // TRK_SIG_W_FAR (the simulated truck's drifts at only 0.003-0.005 rad/s/sqrt(s) between the
    // figure-eight's crossings). Near, where the landing needs the quicker curve, TRK_SIG_W: 0.01
    // everywhere took the full mission's RMS at 4.2 m/s to 1.83 m, but at 6 m/s 2.33 -> 2.66 m
    // (a crossing's reversal followed late), more aborts, and 0.02 everywhere slid two of 100
    // non-RTK landings off the bed's edge just past a crossing. 0.01 far: 1.86 / 2.57 m; 0.02
    // far: 1.95 / 2.34 m (100 seeds, README).
    core::param(&TrackingModule::Params::sig_w_far, "TRK_SIG_W_FAR", 0.02f, 0.f, 2.f, "rad/s/sqrt(s)", "turn model: turn-rate noise while the detections are far (= TRK_SIG_W: off)"),
    core::param(&TrackingModule::Params::far_var, "TRK_FAR_VAR", 1.f, 0.f, 1e4f, "m^2", "turn model: mean detection variance above which it is far"),
    core::param(&TrackingModule::Params::init_var_w, "TRK_INIT_VAR_W", 0.01f, 1e-6f, 1.f, "rad^2/s^2", "turn model: initial turn-rate variance"),
    core::param(&TrackingModule::Params::cam_delay, "TRK_CAM_DELAY", 0.1f, 0.f, 0.5f, "s", "detection latency, exposure to detection (SIM_CAM_DELAY)"),
    core::param(&TrackingModule::Params::nis_gate, "TRK_NIS_GATE", 16.3f, 1.f, 1000.f, "", "innovation gate, NIS of 3 dof (16.3: 99.9 %)"),
    core::param(&TrackingModule::Params::gate_reset, "TRK_GATE_RESET", 4.f, 1.f, 100.f, "", "detections gated in a row that start a new track"),
    core::param(&TrackingModule::Params::man_acc, "TRK_MAN_ACC", 1.f, 0.f, 20.f, "m/s^2", "turn model: manoeuvre an unlikely detection may mean (0 off)"),
    core::param(&TrackingModule::Params::man_nis, "TRK_MAN_NIS", 11.3f, 1.f, 1000.f, "", "turn model: NIS above which a manoeuvre is asked (11.3: 99 %)"),
    core::param(&TrackingModule::Params::bed_h, "TRK_BED_H", 1.f, 0.f, 10.f, "m", "cargo bed's top above the take-off ground"),
    core::param(&TrackingModule::Params::bed_sd, "TRK_BED_SD", 0.1f, 0.f, 10.f, "m", "uncertainty of TRK_BED_H (0: no height prior)"),
    core::param(&TrackingModule::Params::init_var_vz, "TRK_INIT_VAR_VZ", 0.01f, 1e-6f, 1e4f, "m^2/s^2", "initial vertical velocity variance with the height prior"),
    // Confirmation (track_confirmation.hpp): 6 detections in a row, each within 1.2 s of the one
    // before (the 2 Hz camera's next frame, or the one after a miss), on a track at least 1 s old
    // with its horizontal position variance at most 25 m^2 (the initial one, TRK_INIT_VAR_P).
    // False detections in 10 % of the frames (SIM_CAM_FALSE 0.1) begin a run in a frame with the
    // chance 0.1 * 0.9^2 (a detection after two empty frames) and carry it on with 1 - 0.9^2 per
    // detection: 0.1 * 0.9^2 * (1 - 0.9^2)^5 = 2.0e-5 per frame, once in 7 hours at 2 Hz, even if
    // every one of them passed the gate; 4 within 1.5 s would be 0.1 * 0.9^3 * (1 - 0.9^3)^3 =
    // 1.5e-3, once in 6 minutes. The truck seen in every frame confirms 2.5 s after its first
    // detection; with half the frames missed (SIM_CAM_MISS 0.5) a run goes on with 0.75 a step.
    core::param(&TrackingModule::Params::conf_hits, "TRK_CONF_HITS", 6.f, 1.f, 100.f, "", "detections in a row that confirm a track"),
    core::param(&TrackingModule::Params::conf_gap, "TRK_CONF_GAP", 1.2f, 0.05f, 60.f, "s", "largest gap between detections in a confirming run"),
    core::param(&TrackingModule::Params::conf_age, "TRK_CONF_AGE", 1.f, 0.f, 600.f, "s", "youngest track that may be confirmed"),
    core::param(&TrackingModule::Params::conf_var, "TRK_CONF_VAR", 25.f, 0.01f, 1e4f, "m^2", "largest horizontal position variance confirmed"),
};

uint64_t seconds_to_us(float s) { return static_cast<uint64_t>(std::lround(std::fmax(0.f, s) * 1e6f)); }
float us_to_seconds(int64_t us) { return static_cast<float>(us) * 1e-6f; }
}  // namespace

TrackingModule::TrackingModule(const modules::ModuleContext& c)
    : detections_(c.topics.target_position_ned), estimate_(c.topics.target_position_ned_filtered),
      registry_(c.params), clock_(c.clock) {}

bool TrackingModule::init() {
    if (!params_.add(registry_, kParams, p_)) return false;
    ct_.set_measurement_model(Eigen::Matrix<float, 3, kTurnStates>::Identity());
    refresh_params();
    return true;
}

void TrackingModule::refresh_params() {
    if (!params_.changed()) return;
    TargetFilter::StateVector w;
    w << params_.get(p_.sig_px), params_.get(p_.sig_py), params_.get(p_.sig_pz), params_.get(p_.sig_vx),
        params_.get(p_.sig_vy), params_.get(p_.sig_vz);
    if (!configured_) {
        cv_.init(constant_velocity_f(), position_measurement_h(), 1.f / kRateHz, TargetFilter::StateVector::Zero(),
                 TargetFilter::StateVector::Ones(), w);
        noise_ = w;
        configured_ = true;
    } else if (noise_changed<6>(noise_, w, kNoiseTolerance)) {
        cv_.set_system_noise(w);
        noise_ = w;
        DC_LOG_INFO("tracking", "system noise changed: re-discretised");
    }
    turn_noise_.sigma_position = w.head<3>();
    turn_noise_.sigma_velocity = w.tail<3>();
    turn_noise_.sigma_turn_rate = params_.get(p_.sig_w);
    TrackConfirmation::Config cc;
    cc.hits = static_cast<uint32_t>(params_.get(p_.conf_hits));
    cc.max_gap_s = params_.get(p_.conf_gap);
    cc.min_age_s = params_.get(p_.conf_age);
    cc.var_max_m2 = params_.get(p_.conf_var);
    confirmation_.configure(cc);
    const Model m = params_.get(p_.model) == 0 ? Model::ConstantVelocity : Model::ConstantTurn;
    if (m != model_) {
        model_ = m;
        initialised_ = false;  // the other filter has no track: start one on the next detection
        queue_.clear();
        DC_LOG_INFO("tracking", "model %s", m == Model::ConstantTurn ? "coordinated turn" : "constant velocity");
    }
}

uint64_t TrackingModule::latency_us() const {
    return seconds_to_us(params_.get(p_.cam_delay) + kDetectorLatencyS);
}

bool TrackingModule::fresh(uint64_t now_us) const {
    if (last_correction_us_ == 0 || now_us < last_correction_us_) return last_correction_us_ != 0;
    return us_to_seconds(static_cast<int64_t>(now_us - last_correction_us_)) <= params_.get(p_.lost_time);
}

void TrackingModule::start_track(const PendingDetection& d) {
    const float var_p = params_.get(p_.init_var_p);
    const float var_v = params_.get(p_.init_var_v);
    const float bed_sd = params_.get(p_.bed_sd);
    TurnVector x = TurnVector::Zero();
    x.head<3>() = d.position;
    TurnVector var;
    var << var_p, var_p, var_p, var_v, var_v, var_v, params_.get(p_.init_var_w);
    TurnMatrix p = var.asDiagonal();
    apply_height_prior(x, p, params_.get(p_.bed_h), bed_sd * bed_sd, params_.get(p_.init_var_vz));
    if (model_ == Model::ConstantVelocity) {
        cv_.set_state(x.head<6>());
        cv_.set_covariance(p.topLeftCorner<6, 6>());
    } else {
        ct_.set_state(x);
        ct_.set_covariance(p);
    }
    queue_.clear();
    note_precision(d);
    filter_time_us_ = d.exposure_us;
    last_correction_us_ = d.exposure_us;
    gated_in_a_row_ = 0;
    initialised_ = true;
    confirmation_.start(d.exposure_us);
    ++corrections_;
}

void TrackingModule::advance_to(uint64_t horizon_us) {
    if (horizon_us <= filter_time_us_) return;
    if (model_ == Model::ConstantVelocity) {
        cv_.predict();  // the Van Loan step of one task period, which is how far the horizon moves
    } else {
        const float tau = us_to_seconds(static_cast<int64_t>(horizon_us - filter_time_us_));
        const TurnVector& x = ct_.state();
        ct_.predict(turn_transition(x, tau), turn_jacobian(x, tau), turn_process_noise(current_noise(), tau));
    }
    filter_time_us_ = horizon_us;
}

void TrackingModule::fuse(const PendingDetection& d) {
    // The horizon moves in task periods, so it is up to one past the exposure: the measurement is
    // carried that far along the track's velocity, its covariance grown by the velocity's
    // uncertainty over the gap. A detection later than the horizon (a full queue) is carried the
    // same way, and it is the exposure time that makes that honest.
    TurnVector x;
    TurnMatrix p;
    horizon_state(x, p);
    const float gap = us_to_seconds(static_cast<int64_t>(filter_time_us_) - static_cast<int64_t>(d.exposure_us));
    const Eigen::Vector3f z = d.position + x.segment<3>(3) * gap;
    const Eigen::Matrix3f r = d.covariance + gap * gap * p.block<3, 3>(3, 3);
    float nis = 0.f;
    const bool ok = model_ == Model::ConstantVelocity ? cv_.normalised_innovation(z, r, nis)
                                                      : ct_.normalised_innovation(z, r, nis);
    if (!ok) {
        ++rejected_;
        DC_LOG_WARN("tracking", "detection refused: covariance not positive definite");
        return;
    }
    const float gate = params_.get(p_.nis_gate);
    const float manoeuvre_acc = params_.get(p_.man_acc);
    if (nis > params_.get(p_.man_nis) && model_ == Model::ConstantTurn && manoeuvre_acc > 0.f &&
        last_correction_us_ != 0) {
        // A confident track contradicted: an outlier, or the truck changed its curve while the
        // track coasted on the old one (2 Hz detections; at 6 m/s a figure-eight's crossing
        // reversed the turn, the track's velocity swung the other way, the vehicle followed it
        // off the bed and lost the truck). Ask again with the uncertainty such a manoeuvre adds
        // since the last correction and fuse with it; only what is still outside the gate then
        // is dropped, and the track keeps its own covariance.
        const TurnMatrix before = ct_.covariance();
        const float since = std::fmin(2.f, us_to_seconds(static_cast<int64_t>(filter_time_us_) -
                                                         static_cast<int64_t>(last_correction_us_)));
        ct_.set_covariance(before + manoeuvre_noise(ct_.state(), manoeuvre_acc, since));
        float nis_manoeuvre = 0.f;
        if (ct_.normalised_innovation(z, r, nis_manoeuvre) && nis_manoeuvre <= gate) {
            ++manoeuvres_;
            nis = nis_manoeuvre;
        } else {
            ct_.set_covariance(before);
        }
    }
    last_nis_ = nis;
    if (nis > gate) {
        ++gated_;
        if (++gated_in_a_row_ >= static_cast<uint32_t>(params_.get(p_.gate_reset))) {
            ++resets_;
            DC_LOG_WARN("tracking", "%lu detections gated in a row: new track", static_cast<unsigned long>(gated_in_a_row_));
            start_track(d);
        }
        return;
    }
    const bool corrected = model_ == Model::ConstantVelocity ? cv_.correct(z, r) : ct_.correct(z, r);
    if (!corrected) {
        ++rejected_;
        return;
    }
    note_precision(d);
    gated_in_a_row_ = 0;
    if (d.exposure_us > last_correction_us_) last_correction_us_ = d.exposure_us;
    confirmation_.hit(d.exposure_us, horizontal_variance());
    ++corrections_;
}

void TrackingModule::note_precision(const PendingDetection& d) {
    far_ = d.covariance.trace() / 3.f > params_.get(p_.far_var);
}

TurnNoise TrackingModule::current_noise() const {
    TurnNoise n = turn_noise_;
    if (far_) n.sigma_turn_rate = params_.get(p_.sig_w_far);
    return n;
}

float TrackingModule::horizontal_variance() const {
    if (model_ == Model::ConstantTurn) return std::fmax(ct_.covariance()(0, 0), ct_.covariance()(1, 1));
    return std::fmax(cv_.covariance()(0, 0), cv_.covariance()(1, 1));
}

void TrackingModule::horizon_state(TurnVector& x, TurnMatrix& p) const {
    if (model_ == Model::ConstantTurn) {
        x = ct_.state();
        p = ct_.covariance();
        return;
    }
    x.setZero();
    x.head<6>() = cv_.state();
    p.setZero();
    p.topLeftCorner<6, 6>() = cv_.covariance();
}

void TrackingModule::update() {
    refresh_params();
    const uint64_t now = clock_.now_us();

    msg::TargetPositionNed det;
    if (detections_.update(det)) {
        PendingDetection d;
        d.exposure_us = det.timestamp_us != 0 && det.timestamp_us <= now ? det.timestamp_us : now;
        d.position = Eigen::Vector3f(det.position_m[0], det.position_m[1], det.position_m[2]);
        d.covariance = Eigen::Map<const Eigen::Matrix<float, 3, 3, Eigen::RowMajor>>(det.covariance_m2);
        if (!d.position.allFinite() || !d.covariance.allFinite()) {
            ++rejected_;
        } else if (!initialised_ || !fresh(d.exposure_us)) {
            // No track, or one only coasted for longer than TRK_LOST_TIME: start again here.
            start_track(d);
        } else {
            PendingDetection evicted;
            if (!queue_.push(d, evicted)) fuse(evicted);
        }
    }

    if (initialised_) {
        const uint64_t latency = latency_us();
        advance_to(now > latency ? now - latency : 0);
        PendingDetection due;
        while (queue_.pop_due(filter_time_us_, due)) fuse(due);
    }
    publish(now);
}

void TrackingModule::publish(uint64_t now_us) {
    msg::TargetPositionNedFiltered out;
    out.timestamp_us = now_us;
    out.model = static_cast<uint8_t>(model_);
    if (initialised_) {
        // The horizon's state carried to now: the instant the readers act on.
        TurnVector x;
        TurnMatrix p;
        horizon_state(x, p);
        TurnNoise noise = current_noise();
        if (model_ == Model::ConstantVelocity) noise.sigma_turn_rate = 0.f;
        const float tau = us_to_seconds(static_cast<int64_t>(now_us) - static_cast<int64_t>(filter_time_us_));
        const TurnMatrix f = turn_jacobian(x, tau);
        const TurnMatrix pn = f * p * f.transpose() + turn_process_noise(noise, tau);
        x = turn_transition(x, tau);
        const Eigen::Vector3f a = turn_acceleration(x);
        for (int i = 0; i < 3; ++i) {
            out.position_m[i] = x(i);
            out.velocity_m_s[i] = x(i + 3);
            out.accel_m_s2[i] = a(i);
            out.var_position_m2[i] = pn(i, i);
            out.var_velocity_m2_s2[i] = pn(i + 3, i + 3);
            out.cov_pos_vel_m2_s[i] = pn(i, i + 3);
        }
        out.turn_rate_rad_s = x(6);
        out.var_turn_rate = pn(6, 6);
    } else {
        for (int i = 0; i < 3; ++i) {
            out.var_position_m2[i] = 1e6f;
            out.var_velocity_m2_s2[i] = 1e6f;
        }
    }
    for (int i = 0; i < 3; ++i) {
        out.sigma_pos[i] = noise_(i);
        out.sigma_vel[i] = noise_(i + 3);
    }
    out.last_correction_us = last_correction_us_;
    out.corrections = corrections_;
    out.rejected = rejected_;
    out.gated = gated_;
    out.nis = last_nis_;
    out.initialised = initialised_;
    out.valid = initialised_ && fresh(now_us);
    out.confirmed = confirmed();
    estimate_.publish(out);
}

}  // namespace tracking
