#include "firmware/modules/sonar_landing/platform_detector.hpp"

#include <cmath>

namespace sonar_landing {

void PlatformDetector::reset() {
    on_ = false;
    run_ = 0;
    last_step_ = 0.f;
}

PlatformDetector::Edge PlatformDetector::update(float distance_m, bool valid, float height_above_ground_m,
                                                const Eigen::Vector2f& position) {
    const bool ground_visible = sonar_.usable(height_above_ground_m);
    if (!valid || !std::isfinite(distance_m) || !sonar_.usable(distance_m) || !ground_visible) {
        ++ignored_;
        return Edge::None;  // no evidence: keep the state and the run in progress
    }
    const float raw = height_above_ground_m - distance_m;
    last_step_ = raw - ground_ref_;
    if (!ground_known_) {
        // The first reading after a start is taken over the take-off point or a waypoint, not
        // over a platform: it is the ground.
        ground_ref_ = raw;
        ground_known_ = true;
        last_step_ = 0.f;
    } else if (!on_) {
        // Every reading off the platform pulls the reference (the ground's offset drifts with
        // height, tilt and the height estimate by centimetres), each by at most ground_pull_m
        // times the rate: the two readings a rising edge takes to confirm move it 2 cm at most.
        const float pull = std::fmin(std::fmax(raw - ground_ref_, -config_.ground_pull_m), config_.ground_pull_m);
        ground_ref_ += config_.ground_rate * pull;
    }
    const bool against = on_ ? (last_step_ < config_.off_step_m) : (last_step_ > config_.on_step_m);
    if (!against) {
        run_ = 0;
        return Edge::None;
    }
    if (run_ == 0) {
        run_start_ = position;
        run_start_distance_ = distance_m;
        run_start_step_ = last_step_;
    }
    if (++run_ < config_.confirm_samples) return Edge::None;
    run_ = 0;
    on_ = !on_;
    edge_position_ = run_start_;
    edge_distance_ = run_start_distance_;
    edge_step_ = run_start_step_;
    return on_ ? Edge::Rising : Edge::Falling;
}

}  // namespace sonar_landing
