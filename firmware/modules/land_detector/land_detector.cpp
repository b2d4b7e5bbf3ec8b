#include "firmware/modules/land_detector/land_detector.hpp"

#include <cmath>

namespace land_detector {

LandDetector::Output LandDetector::update(const Input& in) {
    float dt = last_us_ ? static_cast<float>(in.timestamp_us - last_us_) * 1e-6f : 0.f;
    last_us_ = in.timestamp_us;
    // Low-pass the acceleration (0.5 s) so a steady reading and a jolt can be told apart.
    float change = 0.f;
    if (!have_lp_) {
        for (int i = 0; i < 3; ++i) accel_lp_[i] = in.acceleration_m_s2[i];
        have_lp_ = true;
    } else {
        float alpha = dt / (0.5f + dt);
        float sq = 0.f;
        for (int i = 0; i < 3; ++i) {
            accel_lp_[i] += alpha * (in.acceleration_m_s2[i] - accel_lp_[i]);
            float d = in.acceleration_m_s2[i] - accel_lp_[i];
            sq += d * d;
        }
        change = std::sqrt(sq);
    }
    Output out;
    // Disarmed on the ground is landed by definition; nothing to wait for.
    if (!in.armed) {
        holding_ = false;
        out.maybe_landed = out.landed = true;
        return out;
    }
    bool quiet = in.thrust < config_.max_thrust && std::fabs(in.vertical_velocity_m_s) < config_.max_climb_rate_m_s &&
                 change < config_.max_accel_change_m_s2;
    if (!quiet) {
        holding_ = false;
        return out;
    }
    if (!holding_) {
        holding_ = true;
        since_us_ = in.timestamp_us;
    }
    out.maybe_landed = true;
    out.landed = static_cast<float>(in.timestamp_us - since_us_) * 1e-6f >= config_.trigger_time_s;
    return out;
}

}  // namespace land_detector
