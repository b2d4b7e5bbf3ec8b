#include "firmware/modules/following/descent_gate.hpp"

#include <cmath>

namespace following {

float DescentGate::blend(float high, float low, float height_m) const {
    const float span = config_.height_high_m - config_.height_low_m;
    if (!(span > 0.f)) return low;
    const float s = std::fmin(1.f, std::fmax(0.f, (height_m - config_.height_low_m) / span));
    return low + s * (high - low);
}

float DescentGate::radius_at(float height_m) const {
    return blend(config_.radius_high_m, config_.radius_low_m, height_m);
}

float DescentGate::speed_at(float height_m) const {
    return blend(config_.speed_high_m_s, config_.speed_low_m_s, height_m);
}

DescentGate::Verdict DescentGate::update(const Inputs& in, float dt) {
    if (!in.track_fresh || !(in.var_horizontal_m2 <= config_.var_max_m2)) {
        inside_s_ = 0.f;
        outside_s_ += dt;
        return Verdict::Lost;
    }
    const bool inside = in.offset.norm() <= radius_at(in.height_m) &&
                        in.relative_velocity.norm() <= speed_at(in.height_m);
    if (!inside) {
        inside_s_ = 0.f;
        outside_s_ += dt;
        return Verdict::Closed;
    }
    outside_s_ = 0.f;
    inside_s_ += dt;
    return inside_s_ >= config_.dwell_s ? Verdict::Open : Verdict::Closed;
}

}  // namespace following
