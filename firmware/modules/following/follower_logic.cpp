#include "firmware/modules/following/follower_logic.hpp"

#include <cmath>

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

void FollowerLogic::start(uint64_t now_us) {
    aborts_ = 0;
    last_update_us_ = 0;
    ref_valid_ = false;
    search_start_us_ = now_us;
    enter(State::Search, now_us);
}

void FollowerLogic::enter(State s, uint64_t now_us) {
    if (s == State::Search) {
        search_start_us_ = now_us;
        ref_valid_ = false;  // a new track starts from its first estimate, not from the old one
    }
    if (s == State::Approach || s == State::Search) height_ = config_.follow_height_m;
    no_truck_samples_ = 0;
    state_ = s;
    state_since_us_ = now_us;
}

bool FollowerLogic::fresh(const Inputs& in) const {
    if (!in.target.initialised || in.target.last_correction_us == 0) return false;
    const float age_s = static_cast<float>(in.now_us - in.target.last_correction_us) * 1e-6f;
    return age_s <= config_.stale_time_s;
}

bool FollowerLogic::track_good(const Inputs& in) const {
    return fresh(in) && in.target.var_position.head<2>().maxCoeff() <= config_.var_gate_m2;
}

void FollowerLogic::smooth(const Target& target, float dt) {
    Eigen::Vector3f velocity = target.velocity;
    const float speed = velocity.head<2>().norm();
    if (speed > config_.target_speed_max_m_s) velocity.head<2>() *= config_.target_speed_max_m_s / speed;
    if (!ref_valid_) {
        ref_position_ = target.position;
        ref_velocity_ = velocity;
        ref_valid_ = true;
        return;
    }
    const float kv = std::fmin(1.f, dt / config_.smooth_velocity_s);
    const float kp = std::fmin(1.f, dt / config_.smooth_position_s);
    ref_velocity_ += kv * (velocity - ref_velocity_);
    ref_position_ += ref_velocity_ * dt;
    ref_position_ += kp * (target.position - ref_position_);
}

FollowerLogic::Outputs FollowerLogic::update(const Inputs& in) {
    Outputs out;
    const float dt_state = static_cast<float>(in.now_us - state_since_us_) * 1e-6f;
    // Step since the previous call, bounded so a long gap cannot drop the vehicle at once.
    const float dt = last_update_us_ == 0 ? 0.f : std::fmin(0.1f, static_cast<float>(in.now_us - last_update_us_) * 1e-6f);
    last_update_us_ = in.now_us;
    const bool good = track_good(in);
    if (in.target.initialised) smooth(in.target, dt);
    Target ref = in.target;  // the smoothed target, what the vehicle follows
    if (ref_valid_) {
        ref.position = ref_position_;
        ref.velocity = ref_velocity_;
    }
    const Eigen::Vector3f above = ref.position - Eigen::Vector3f(0.f, 0.f, height_);
    const float horizontal = (in.position.head<2>() - ref.position.head<2>()).norm();
    const float agl = -in.position.z();
    // Something (the truck) under the vehicle, as the sonar sees it; no evidence when invalid.
    const bool sonar_says_truck = in.sonar_valid && (agl - in.sonar_distance_m) > config_.sonar_step_m;
    const bool sonar_says_ground = in.sonar_valid && !sonar_says_truck;

    out.setpoint = above;
    out.velocity_ff = ref.velocity;
    // Close to the target the vehicle only needs to catch up by a little: a gentle speed limit
    // keeps the attitude, and so the camera, steady; far away it may fly at full speed.
    const bool over_target = state_ == State::Follow || state_ == State::Descend || state_ == State::Land;
    out.speed_limit_m_s =
        over_target ? std::fmin(config_.max_speed_m_s, out.velocity_ff.head<2>().norm() + config_.catch_up_speed_m_s)
                    : config_.max_speed_m_s;

    switch (state_) {
        case State::Search: {
            out.setpoint = Eigen::Vector3f(in.position.x(), in.position.y(), -config_.search_height_m);
            out.velocity_ff.setZero();
            // A fresh detection, even one still too uncertain to follow: stop sweeping and keep
            // the camera on it (automatic), so the next detections come and the variance drops.
            if (fresh(in)) {
                out.gimbal_automatic = true;
                if (good) enter(State::Approach, in.now_us);
                break;
            }
            out.gimbal_automatic = false;
            out.gimbal_pitch_rad = config_.sweep_pitch_rad;
            const float t = static_cast<float>(in.now_us - search_start_us_) * 1e-6f;
            // Triangle sweep over +-pi: the whole horizon once every 4 pi / rate seconds.
            const float period = 4.f * 3.14159265f / config_.sweep_rate_rad_s;
            const float phase = std::fmod(t, period) / period;
            out.gimbal_yaw_rad = 3.14159265f * (phase < 0.5f ? 4.f * phase - 1.f : 3.f - 4.f * phase);
            if (good) enter(State::Approach, in.now_us);
            break;
        }
        case State::Approach:
            if (!good) {
                enter(State::Search, in.now_us);
                break;
            }
            if (horizontal <= config_.approach_radius_m) enter(State::Follow, in.now_us);
            break;
        case State::Follow:
            if (!good) {
                enter(State::Search, in.now_us);
                break;
            }
            if (horizontal > 2.f * config_.approach_radius_m) {
                enter(State::Approach, in.now_us);
                break;
            }
            if (dt_state >= config_.follow_time_s) enter(State::Descend, in.now_us);
            break;
        case State::Descend:
            // Low over the truck the camera may lose it; while the sonar still sees the bed below,
            // the descent goes on with the tracker's prediction, otherwise abort.
            if (!good && !sonar_says_truck) {
                enter(State::Abort, in.now_us);
                break;
            }
            if (horizontal > 3.f * config_.approach_radius_m) {
                enter(State::Follow, in.now_us);
                break;
            }
            // Lower the height only while keeping up with the target horizontally (the track is
            // noisy at the metre level, so the band is twice the approach radius).
            if (horizontal <= 2.f * config_.approach_radius_m) height_ -= config_.descend_speed_m_s * dt;
            if (height_ <= config_.land_height_m) enter(State::Land, in.now_us);
            break;
        case State::Land: {
            // Low over the truck the camera track may drop out; keep the last velocity, descend,
            // and let the sonar judge: ground below means the truck is gone.
            height_ -= config_.land_speed_m_s * dt;
            out.setpoint = ref.position - Eigen::Vector3f(0.f, 0.f, height_);
            const bool committed = agl + ref.position.z() < config_.commit_height_m;
            if (committed) {
                no_truck_samples_ = 0;
            } else if (sonar_says_ground) {
                if (++no_truck_samples_ >= 3) {
                    ++aborts_;
                    enter(State::Abort, in.now_us);
                    break;
                }
            } else if (sonar_says_truck) {
                no_truck_samples_ = 0;
            }
            if (in.landed) {
                out.request_disarm = true;
                if (!in.armed) enter(State::Done, in.now_us);
            }
            break;
        }
        case State::Abort:
            // Climb straight up, keep the horizontal velocity of the track, then search or follow.
            out.setpoint = Eigen::Vector3f(in.position.x(), in.position.y(), ref.position.z() - config_.follow_height_m);
            out.velocity_ff = Eigen::Vector3f(ref.velocity.x(), ref.velocity.y(), 0.f);
            if (in.position.z() <= out.setpoint.z() + 0.5f) enter(good ? State::Approach : State::Search, in.now_us);
            break;
        case State::Done:
            out.setpoint = in.position;
            out.velocity_ff.setZero();
            break;
    }
    return out;
}

}  // namespace following
