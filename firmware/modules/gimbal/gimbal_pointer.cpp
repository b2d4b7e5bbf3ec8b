#include "firmware/modules/gimbal/gimbal_pointer.hpp"

#include <cmath>

#include "firmware/core/angles.hpp"

namespace gimbal {

namespace {
constexpr float kTwoPi = 2.f * core::kPi;
}  // namespace

void GimbalPointer::configure(const Config& c) {
    config_ = c;
    hold_.configure(c.hold);
}

void GimbalPointer::reset(float pitch_rad, float yaw_rad) {
    pitch_ = pitch_rad;
    yaw_ = yaw_rad;
    hold_.reset();
}

float pitch_in_yaw_plane(const Eigen::Vector3f& d, float yaw_rad) {
    const float along = d.x() * std::cos(yaw_rad) + d.y() * std::sin(yaw_rad);
    return -std::atan2(d.z(), along);
}

float lead_yaw(const Eigen::Vector3f& lead_ned, const Eigen::Quaternionf& q_body_to_ned, float min_off_vertical_rad) {
    if (!lead_ned.allFinite()) return NAN;
    const float horizontal = lead_ned.head<2>().norm();
    if (!(std::atan2(horizontal, std::fabs(lead_ned.z())) > min_off_vertical_rad)) return NAN;
    const Eigen::Vector3f x = q_body_to_ned.normalized() * Eigen::Vector3f::UnitX();
    const float heading = std::atan2(x.y(), x.x());
    return core::wrap_pi(std::atan2(lead_ned.y(), lead_ned.x()) - heading);
}

float nearest_yaw(float yaw_rad, float current_rad, float limit_rad, float tolerance_rad) {
    float best = NAN;
    for (float candidate : {yaw_rad, yaw_rad - kTwoPi, yaw_rad + kTwoPi}) {
        if (std::fabs(candidate) > limit_rad + tolerance_rad) continue;
        candidate = std::fmax(-limit_rad, std::fmin(limit_rad, candidate));
        if (std::isnan(best) || std::fabs(candidate - current_rad) < std::fabs(best - current_rad)) best = candidate;
    }
    if (std::isnan(best)) best = std::fmax(-limit_rad, std::fmin(limit_rad, yaw_rad));
    return best;
}

GimbalAngles GimbalPointer::update(const Eigen::Vector3f& direction_ned, const Eigen::Quaternionf& q_body_to_ned,
                                   float dt_s, const Eigen::Vector3f& lead_ned) {
    const GimbalAngles direct = point_at(direction_ned, q_body_to_ned, yaw_);
    GimbalAngles wanted = hold_.choose(direction_ned, q_body_to_ned, direct, yaw_);
    if (hold_.holding()) {
        const float lead = lead_yaw(lead_ned, q_body_to_ned, config_.lead_min_rad);
        if (std::isfinite(lead)) wanted.yaw_rad = lead;
    }
    GimbalAngles out;
    out.yaw_defined = direct.yaw_defined;
    if (!std::isfinite(wanted.yaw_rad) || !std::isfinite(wanted.pitch_rad)) {
        out.pitch_rad = pitch_;
        out.yaw_rad = yaw_;
        return out;
    }
    const float goal = nearest_yaw(wanted.yaw_rad, yaw_, config_.yaw_limit_rad, config_.wrap_tolerance_rad);
    float step = goal - yaw_;
    if (config_.yaw_rate_rad_s > 0.f) {
        const float most = config_.yaw_rate_rad_s * std::fmax(0.f, dt_s);
        step = std::fmax(-most, std::fmin(most, step));
    }
    yaw_ += step;
    const Eigen::Vector3f d = q_body_to_ned.normalized().conjugate() * direction_ned;
    pitch_ = pitch_in_yaw_plane(d, yaw_);
    out.pitch_rad = pitch_;
    out.yaw_rad = yaw_;
    return out;
}

}  // namespace gimbal
