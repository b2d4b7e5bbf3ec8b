#include "firmware/modules/sonar_landing/sonar_landing_controller.hpp"

#include <cmath>

namespace sonar_landing {

const char* SonarLandingController::state_name(State s) {
    switch (s) {
        case State::Idle: return "idle";
        case State::Climb: return "climb";
        case State::Search: return "search";
        case State::PassStart: return "pass_start";
        case State::Pass: return "pass";
        case State::Centre: return "centre";
        case State::Land: return "land";
        case State::Done: return "done";
        case State::Failed: return "failed";
    }
    return "?";
}

void SonarLandingController::configure(const Config& config) {
    config_ = config;
    detector_.configure(config.detector, config.sonar);
}

void SonarLandingController::start(const Eigen::Vector3f& position) {
    // The footprint is smallest at the tallest platform, so that is the swath we can count on.
    const float distance_to_top = config_.search_height_m - config_.platform_max_height_m;
    const float footprint = config_.sonar.footprint_radius(distance_to_top);
    spacing_ = track_spacing(footprint, config_.pad_size_m, config_.overlap);
    // A pass runs through a point that may lie on the very edge of the detection region (the pad
    // grown by the footprint), so each half must span that region's whole width, plus room to
    // confirm the far edge before the pass ends.
    pass_half_length_ = config_.pad_size_m + 2.f * config_.sonar.footprint_radius(config_.search_height_m) + 1.f;
    const float margin = 0.5f * config_.pad_size_m + footprint;
    pattern_count_ = make_pattern(config_.pattern, config_.area, spacing_, margin, pattern_, kMaxPatternPoints);
    pattern_index_ = 0;
    detector_.reset();
    passes_ = 0;
    search_misses_ = 0;
    settling_ = false;
    hold_ = Eigen::Vector3f(position.x(), position.y(), search_z());
    state_ = pattern_count_ > 0 ? State::Climb : State::Failed;
}

bool SonarLandingController::reached(const Eigen::Vector3f& position, const Eigen::Vector3f& target) const {
    return (position - target).norm() <= config_.accept_radius_m;
}

void SonarLandingController::begin_pass(int axis, const Eigen::Vector2f& through, float speed) {
    pass_axis_ = axis;
    pass_speed_ = speed;
    Eigen::Vector2f dir = axis == 0 ? Eigen::Vector2f(1.f, 0.f) : Eigen::Vector2f(0.f, 1.f);
    const Eigen::Vector2f a = through - dir * pass_half_length_;
    const Eigen::Vector2f b = through + dir * pass_half_length_;
    pass_start_ = Eigen::Vector3f(a.x(), a.y(), search_z());
    pass_end_ = Eigen::Vector3f(b.x(), b.y(), search_z());
    pass_rise_seen_ = false;
    state_ = State::PassStart;
}

SonarLandingController::Outputs SonarLandingController::update(const Inputs& in) {
    Outputs out;
    const Eigen::Vector2f here = in.position.head<2>();
    PlatformDetector::Edge edge = PlatformDetector::Edge::None;
    if (in.sonar_updated) edge = detector_.update(in.sonar_distance_m, in.sonar_valid, -in.position.z(), here);

    switch (state_) {
        case State::Idle:
        case State::Done:
        case State::Failed:
            out.setpoint = in.position;
            break;

        case State::Climb:
            out.setpoint = hold_;
            out.speed_limit_m_s = config_.search_speed_m_s;
            if (reached(in.position, hold_)) state_ = State::Search;
            break;

        case State::Search: {
            const Eigen::Vector2f& wp = pattern_[pattern_index_];
            out.setpoint = Eigen::Vector3f(wp.x(), wp.y(), search_z());
            out.speed_limit_m_s = config_.search_speed_m_s;
            if (edge == PlatformDetector::Edge::Rising) {
                first_hit_ = detector_.edge_position();
                pass_number_ = 0;
                begin_pass(0, first_hit_, config_.coarse_speed_m_s);
                break;
            }
            if ((in.position - out.setpoint).norm() <= 1.f) {
                if (++pattern_index_ >= pattern_count_) {
                    // Nothing found: fly the pattern once more (a platform seen through noise
                    // dropouts), then give up.
                    pattern_index_ = 0;
                    if (++search_misses_ >= 2) state_ = State::Failed;
                }
            }
            break;
        }

        case State::PassStart:
            out.setpoint = pass_start_;
            out.speed_limit_m_s = config_.coarse_speed_m_s;
            if (reached(in.position, pass_start_)) {
                detector_.reset();  // the pass starts off the platform by construction
                state_ = State::Pass;
            }
            break;

        case State::Pass: {
            out.setpoint = pass_end_;
            out.speed_limit_m_s = pass_speed_;
            const float along = detector_.edge_position()(pass_axis_);
            if (edge == PlatformDetector::Edge::Rising) {
                pass_rise_seen_ = true;
                pass_rise_ = along;
            } else if (edge == PlatformDetector::Edge::Falling && pass_rise_seen_) {
                const float mid = 0.5f * (pass_rise_ + along);
                ++passes_;
                Eigen::Vector2f through = pass_number_ == 0 ? first_hit_ : centre_;
                through(pass_axis_) = mid;
                centre_ = through;
                if (++pass_number_ >= 3) {
                    hold_ = Eigen::Vector3f(centre_.x(), centre_.y(), search_z());
                    settling_ = false;
                    state_ = State::Centre;
                } else {
                    begin_pass(pass_axis_ == 0 ? 1 : 0, centre_, config_.fine_speed_m_s);
                }
                break;
            }
            if (reached(in.position, pass_end_)) {
                // Crossed without a complete chord: back to the pattern where it was.
                state_ = State::Search;
            }
            break;
        }

        case State::Centre:
            out.setpoint = hold_;
            out.speed_limit_m_s = config_.fine_speed_m_s;
            if (!reached(in.position, hold_)) {
                settling_ = false;
                break;
            }
            if (!settling_) {
                settling_ = true;
                settle_start_us_ = in.now_us;
            }
            if (in.now_us - settle_start_us_ >= static_cast<uint64_t>(config_.settle_time_s * 1e6f)) {
                if (detector_.on_platform()) {
                    state_ = State::Land;
                } else {
                    // The estimate is off the pad (a disturbed pass): measure again from here.
                    pass_number_ = 0;
                    first_hit_ = centre_;
                    begin_pass(0, centre_, config_.coarse_speed_m_s);
                }
            }
            break;

        case State::Land:
            out.setpoint = Eigen::Vector3f(hold_.x(), hold_.y(), in.position.z());
            out.request_land = true;
            if (in.landed) {
                out.request_disarm = true;
                if (!in.armed) state_ = State::Done;
            }
            break;
    }
    if (state_ == State::Idle || state_ == State::Done || state_ == State::Failed) out.setpoint = in.position;
    return out;
}

}  // namespace sonar_landing
