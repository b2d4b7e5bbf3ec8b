#include "firmware/modules/sonar_landing/platform_detector.hpp"

#include <cmath>

namespace sonar_landing {

float SonarGeometry::sensitive_reach(float radius_m, const Eigen::Vector2f& lean, const Eigen::Vector2f& d,
                                     float step_m, float threshold_m, float* per_step, float* across) {
    if (per_step != nullptr) *per_step = 0.f;
    if (across != nullptr) *across = 0.f;
    const float tan_tilt = lean.norm();
    const float sin_tilt = tan_tilt / std::sqrt(1.f + tan_tilt * tan_tilt);
    const float margin = step_m - threshold_m;
    if (!(radius_m > 0.f) || !(margin > 0.f) || !(sin_tilt * 2.f * radius_m > margin)) return radius_m;
    const float g = margin / sin_tilt;          // < 2 r: the segment [rim away from the lean, + g]
    const Eigen::Vector2f b = lean / tan_tilt;  // towards the lean
    // The footprint centred on 0, the segment is {q : q.b < g - r}. Along d the disk's own
    // extreme r d is in it when r (d.b) <= g - r; otherwise the segment's chord's end is:
    // (g - r) c + w s, c = d.b, s = |d x b|, w = sqrt(r^2 - (r - g)^2) the half chord.
    const float c = d.dot(b);
    if (radius_m * c <= g - radius_m) return radius_m;
    const float s = std::sqrt(std::fmax(1.f - c * c, 0.f));
    const float w = std::sqrt(std::fmax(radius_m * radius_m - (radius_m - g) * (radius_m - g), 0.f));
    if (per_step != nullptr) {
        const float per_g = c + (w > 1e-4f ? s * (radius_m - g) / w : 0.f);
        *per_step = per_g / sin_tilt;
    }
    if (across != nullptr) *across = w * s;
    return (g - radius_m) * c + w * s;
}

void PlatformDetector::reset() {
    on_ = false;
    run_ = 0;
    last_step_ = 0.f;
    top_level_ = 0.f;
}

float PlatformDetector::fall_step_m() const {
    const bool tall = config_.tall_top_m > 0.f && top_level_ >= config_.tall_top_m;
    return tall ? std::fmax(config_.off_step_m, 0.5f * top_level_) : config_.off_step_m;
}

PlatformDetector::Edge PlatformDetector::update(float distance_m, bool valid, float height_above_ground_m,
                                                const Eigen::Vector2f& position, const Eigen::Vector2f& lean) {
    const bool ground_visible = sonar_.usable(height_above_ground_m);
    if (!valid || !std::isfinite(distance_m) || !sonar_.usable(distance_m) || !ground_visible) {
        ++ignored_;
        return Edge::None;  // no evidence: keep the state and the run in progress
    }
    const float raw = height_above_ground_m - distance_m;
    const float previous_step = last_step_;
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
    if (on_ && config_.tall_top_m > 0.f && last_step_ >= config_.tall_top_m &&
        last_step_ - previous_step > 0.5f * last_step_ && top_level_ < 0.5f * last_step_) {
        // A tall top's rise is one reading from ground to top (its rim meets the top's corner):
        // a low top seen tilted ramps up by a few centimetres a reading instead, never this.
        run_ = 0;
        top_level_ = last_step_;
        edge_position_ = position;
        edge_distance_ = distance_m;
        edge_step_ = last_step_;
        edge_lean_ = lean;
        return Edge::Rerise;
    }
    const bool against = on_ ? (last_step_ < fall_step_m()) : (last_step_ > config_.on_step_m);
    if (!against) {
        run_ = 0;
        // The top's height: readings of its side wall (between half of it and the ground) are
        // no part of it.
        if (on_) top_level_ += (top_level_ > 0.f ? 0.2f : 1.f) * (last_step_ - top_level_);
        return Edge::None;
    }
    if (run_ == 0) {
        run_start_ = position;
        run_start_distance_ = distance_m;
        run_start_step_ = last_step_;
        run_start_lean_ = lean;
    }
    if (++run_ < config_.confirm_samples) return Edge::None;
    run_ = 0;
    on_ = !on_;
    top_level_ = on_ ? last_step_ : 0.f;
    edge_position_ = run_start_;
    edge_distance_ = run_start_distance_;
    edge_step_ = run_start_step_;
    edge_lean_ = run_start_lean_;
    return on_ ? Edge::Rising : Edge::Falling;
}

}  // namespace sonar_landing
