#include "firmware/modules/following/follower_logic.hpp"

#include <cmath>

#include "firmware/core/angles.hpp"

namespace following {

const char* FollowerLogic::state_name(State s) {
    switch (s) {
        case State::Search: return "search";
        case State::Approach: return "approach";
        case State::Follow: return "follow";
        case State::Descend: return "descend";
        case State::Land: return "land";
        case State::Abort: return "abort";
        case State::Done: return "done";
    }
    return "?";
}

void FollowerLogic::configure(const Config& c) {
    config_ = c;
    guidance_.configure(c.guidance);
    gate_.configure(c.gate);
}

float facing_yaw(const Eigen::Vector2f& to_bed, float height_m, float held_rad, float hold_rad, float release_rad,
                 bool& facing) {
    const float off_vertical = std::atan2(to_bed.norm(), std::fmax(0.f, height_m));
    if (off_vertical > release_rad) facing = true;
    else if (off_vertical < hold_rad) facing = false;
    return facing ? std::atan2(to_bed.y(), to_bed.x()) : held_rad;
}

Eigen::Vector2f pursuit_point(const Eigen::Vector2f& vehicle, const Eigen::Vector2f& bed, float pursue_range_m) {
    const Eigen::Vector2f away = vehicle - bed;
    const float distance = away.norm();
    if (!(distance > pursue_range_m) || !away.allFinite()) return vehicle;
    return bed + away * (pursue_range_m / distance);
}

void FollowerLogic::face(const Eigen::Vector2f& to_bed, float height_m, float dt_s) {
    if (!config_.face_target) {
        yaw_sp_ = yaw_goal_ = 0.f;
        return;
    }
    yaw_goal_ = facing_yaw(to_bed, height_m, yaw_goal_, config_.face_hold_rad, config_.face_release_rad, facing_);
    float step = core::wrap_pi(yaw_goal_ - yaw_sp_);
    if (config_.face_rate_rad_s > 0.f) {
        const float most = config_.face_rate_rad_s * dt_s;
        step = std::fmax(-most, std::fmin(most, step));
    }
    yaw_sp_ = core::wrap_pi(yaw_sp_ + step);
}

void FollowerLogic::start(uint64_t now_us) {
    aborts_ = 0;
    yaw_sp_ = yaw_goal_ = 0.f;
    facing_ = false;
    last_update_us_ = 0;
    search_start_us_ = now_us;
    enter(State::Search, now_us);
}

void FollowerLogic::enter(State s, uint64_t now_us) {
    if (s == State::Search) {
        search_start_us_ = now_us;
        guidance_.reset();  // a new track is closed on from scratch, not from the old correction
    }
    if (s == State::Approach || s == State::Search || s == State::Abort) height_ = config_.follow_height_m;
    gate_.reset();
    no_truck_samples_ = 0;
    committed_ = false;
    state_ = s;
}

void FollowerLogic::abort(uint64_t now_us) {
    ++aborts_;
    enter(State::Abort, now_us);
}

float FollowerLogic::track_age_s(const Inputs& in) {
    if (!in.target.initialised || in.target.last_correction_us == 0) return 1e9f;
    if (in.now_us <= in.target.last_correction_us) return 0.f;
    return static_cast<float>(in.now_us - in.target.last_correction_us) * 1e-6f;
}

bool FollowerLogic::fresh(const Inputs& in) const { return track_age_s(in) <= config_.stale_time_s; }

bool FollowerLogic::track_good(const Inputs& in) const {
    return fresh(in) && in.target.track.var_position.head<2>().maxCoeff() <= config_.var_gate_m2;
}

bool FollowerLogic::velocity_known(const Inputs& in) const {
    return in.target.track.var_velocity.head<2>().maxCoeff() <= config_.var_velocity_gate_m2_s2;
}

bool FollowerLogic::pursuing(const Inputs& in) const {
    return config_.pursue_range_m > 0.f && in.target.initialised && in.target.confirmed && in.navigation_ok &&
           track_age_s(in) <= config_.pursue_time_s;
}

FollowerLogic::Outputs FollowerLogic::update(const Inputs& in) {
    Outputs out;
    // Step since the previous call, bounded so a long gap cannot drop the vehicle at once.
    const float dt = last_update_us_ == 0 ? 0.f : std::fmin(0.1f, static_cast<float>(in.now_us - last_update_us_) * 1e-6f);
    last_update_us_ = in.now_us;
    const bool good = track_good(in);
    // The bed when the setpoint will be flown to, not when the track was last computed.
    const float horizon_s =
        static_cast<float>(static_cast<int64_t>(in.now_us - in.target.timestamp_us)) * 1e-6f + config_.lead_time_s;
    const tracking::TrackState bed =
        in.target.initialised ? tracking::predict_track(in.target.track, horizon_s) : in.target.track;
    const Eigen::Vector2f offset = in.position.head<2>() - bed.position.head<2>();
    const float horizontal = offset.norm();
    const float height = bed.position.z() - in.position.z();  // vehicle above the bed
    const float agl = -in.position.z();
    // Something (the truck) under the vehicle, as the sonar sees it; no evidence when invalid.
    const bool sonar_says_truck = in.sonar_valid && (agl - in.sonar_distance_m) > config_.sonar_step_m;
    const bool sonar_says_ground = in.sonar_valid && !sonar_says_truck;

    DescentGate::Inputs gi;
    gi.offset = offset;
    gi.relative_velocity = in.velocity.head<2>() - bed.velocity.head<2>();
    gi.var_horizontal_m2 = bed.var_position.head<2>().maxCoeff();
    gi.height_m = height;
    gi.track_fresh = fresh(in);
    out.gate = gate_.update(gi, dt);

    float descent_rate = 0.f;  // commanded descent, fed forward so the height does not lag
    // The gate open on a trusted fix: what lets the vehicle go lower.
    const bool descent_open = out.gate == DescentGate::Verdict::Open && in.navigation_ok;
    switch (state_) {
        case State::Search: {
            // A fresh detection, even one still too uncertain to follow: stop sweeping and keep
            // the camera on it (automatic), so the next detections come and the variance drops.
            if (fresh(in) || pursuing(in)) {
                out.gimbal_automatic = true;
            } else {
                out.gimbal_automatic = false;
                out.gimbal_pitch_rad = config_.sweep_pitch_rad;
                const float t = static_cast<float>(in.now_us - search_start_us_) * 1e-6f;
                // Triangle sweep over +-pi: the whole horizon once every 4 pi / rate seconds.
                const float period = 4.f * core::kPi / config_.sweep_rate_rad_s;
                const float phase = std::fmod(t, period) / period;
                out.gimbal_yaw_rad = core::kPi * (phase < 0.5f ? 4.f * phase - 1.f : 3.f - 4.f * phase);
            }
            if (good && velocity_known(in)) enter(State::Approach, in.now_us);
            break;
        }
        case State::Approach:
            if (!good) enter(State::Search, in.now_us);
            else if (horizontal <= config_.approach_radius_m) enter(State::Follow, in.now_us);
            break;
        case State::Follow:
            if (!good) enter(State::Search, in.now_us);
            else if (horizontal > 2.f * config_.approach_radius_m) enter(State::Approach, in.now_us);
            else if (descent_open) enter(State::Descend, in.now_us);
            break;
        case State::Descend:
            if (!good) {
                abort(in.now_us);
                break;
            }
            // Outside the gate the height is held: the guidance closes the gap first.
            if (descent_open) descent_rate = config_.descend_speed_m_s;
            height_ -= descent_rate * dt;
            if (height_ <= config_.land_height_m) enter(State::Land, in.now_us);
            break;
        case State::Land: {
            if (!committed_ && height < config_.commit_height_m) {
                committed_ = true;
                committed_at_us_ = in.now_us;
                commit_bed_position_ = bed.position.head<2>();
                commit_bed_velocity_ = bed.velocity.head<2>();
                no_truck_samples_ = 0;
            }
            const bool committed = committed_;
            if (committed && !in.landed &&
                static_cast<float>(in.now_us - committed_at_us_) * 1e-6f > config_.commit_timeout_s) {
                abort(in.now_us);
                break;
            }
            if (committed && !in.landed && height < -config_.below_bed_abort_m) {
                if (!sonar_says_ground) {
                    no_truck_samples_ = 0;
                } else if (++no_truck_samples_ >= 3) {
                    abort(in.now_us);
                    break;
                }
            }
            const bool final_metre = height < config_.final_height_m;
            if (!committed) {
                // Ground below where the bed should be: the truck is not under the vehicle.
                if (sonar_says_ground) {
                    if (++no_truck_samples_ >= 3) {
                        abort(in.now_us);
                        break;
                    }
                } else if (sonar_says_truck) {
                    no_truck_samples_ = 0;
                }
                if (!fresh(in) || !in.navigation_ok) {
                    abort(in.now_us);
                    break;
                }
                // In the final metre there is no time left to correct: outside the gate for
                // longer than a noise blip is an abort, upwards, and a new attempt.
                if (final_metre && out.gate != DescentGate::Verdict::Open &&
                    (out.gate == DescentGate::Verdict::Lost || gate_.outside_for_s() >= config_.abort_gate_time_s)) {
                    abort(in.now_us);
                    break;
                }
                if (final_metre && track_age_s(in) > config_.final_stale_time_s) {
                    abort(in.now_us);
                    break;
                }
            }
            if (committed || final_metre || out.gate == DescentGate::Verdict::Open) descent_rate = config_.land_speed_m_s;
            height_ -= descent_rate * dt;
            if (in.landed) {
                out.request_disarm = true;
                if (!in.armed) enter(State::Done, in.now_us);
            }
            break;
        }
        case State::Abort:
            if (height >= config_.follow_height_m - 0.5f) enter(good ? State::Follow : State::Search, in.now_us);
            break;
        case State::Done:
            break;
    }

    if (state_ == State::Search) {
        const Eigen::Vector2f to = pursuing(in) ? pursuit_point(in.position.head<2>(), bed.position.head<2>(), config_.pursue_range_m)
                                                : Eigen::Vector2f(in.position.head<2>());
        out.setpoint = Eigen::Vector3f(to.x(), to.y(), -config_.search_height_m);
        out.velocity_ff.setZero();
        out.speed_limit_m_s = config_.guidance.max_speed_m_s;
    } else if (state_ == State::Done) {
        out.setpoint = in.position;
        out.velocity_ff.setZero();
        out.speed_limit_m_s = config_.guidance.max_speed_m_s;
    } else if (state_ == State::Land && committed_) {
        // Committed: the camera is too close to see the bed and the track drifts off it, so the
        // vehicle stops steering by it. Until the land detector's word it flies onto the bed as
        // it was at the commit, carried on at the velocity it had then (no turn: the track's turn
        // rate, unseen from this close, would swing it); down, or with commit_dead_reckoning off,
        // it keeps its own horizontal velocity (the truck's, once on the bed, friction does the
        // rest). It pushes down all the while, so the thrust drops and the land detector can tell.
        Eigen::Vector2f to = in.position.head<2>();
        Eigen::Vector2f velocity = in.velocity.head<2>();
        if (config_.commit_dead_reckoning && !in.landed) {
            const float since = static_cast<float>(in.now_us - committed_at_us_) * 1e-6f;
            to = commit_bed_position_ + commit_bed_velocity_ * since;
            velocity = commit_bed_velocity_;
        }
        out.setpoint = Eigen::Vector3f(to.x(), to.y(), bed.position.z() - height_);
        out.velocity_ff = Eigen::Vector3f(velocity.x(), velocity.y(), descent_rate);
        out.speed_limit_m_s = config_.guidance.max_speed_m_s;
        out.yaw_free = true;
    } else {
        const InterceptGuidance::Outputs g =
            guidance_.update(in.position.head<2>(), bed.position.head<2>(), bed.velocity.head<2>(), dt);
        out.setpoint = Eigen::Vector3f(g.setpoint.x(), g.setpoint.y(), bed.position.z() - height_);
        out.velocity_ff = Eigen::Vector3f(g.velocity_ff.x(), g.velocity_ff.y(), bed.velocity.z() + descent_rate);
        if (config_.accel_feed_forward && in.target.initialised) {
            out.accel_ff = tracking::turn_acceleration(bed.velocity, bed.turn_rate);
        }
        out.speed_limit_m_s = g.speed_limit_m_s;
        if (in.target.initialised && state_ != State::Approach) face(-offset, height, dt);
    }
    out.yaw_rad = yaw_sp_;
    return out;
}

}  // namespace following
