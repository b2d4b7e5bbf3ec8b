#include "firmware/modules/control/mixer.hpp"

#include <Eigen/LU>
#include <cmath>

namespace control {

namespace {
// Signs per motor (rows) for roll (x), pitch (y), yaw (z): roll right needs the left motors,
// pitch up the front ones, yaw right (clockwise from above) the CCW propellers.
constexpr float kSigns[4][3] = {
    {-1.f, +1.f, +1.f},  // 1 front-right, CCW
    {+1.f, -1.f, +1.f},  // 2 rear-left, CCW
    {+1.f, +1.f, -1.f},  // 3 front-left, CW
    {-1.f, -1.f, -1.f},  // 4 rear-right, CW
};

void range_of(const Eigen::Vector4f& v, float& lo, float& hi) {
    lo = v.minCoeff();
    hi = v.maxCoeff();
}
}  // namespace

QuadXMixer::QuadXMixer(float scale) {
    for (int m = 0; m < 4; ++m) {
        for (int a = 0; a < 3; ++a) matrix_(m, a) = scale * kSigns[m][a];
        matrix_(m, 3) = 1.f;
    }
    inverse_ = matrix_.inverse();
}

QuadXMixer::Result QuadXMixer::mix(const Eigen::Vector3f& torque, float thrust) const {
    Result r;
    const Eigen::Vector3f t = torque.cwiseMax(-1.f).cwiseMin(1.f);
    if (!(t == torque)) r.saturated = true;
    thrust = std::fmax(0.f, std::fmin(1.f, thrust));

    Eigen::Vector4f rp = matrix_.col(0) * t.x() + matrix_.col(1) * t.y();
    float lo, hi;
    range_of(rp, lo, hi);
    if (hi - lo > 1.f) {
        rp *= 1.f / (hi - lo);
        r.saturated = true;
    }

    Eigen::Vector4f yaw = matrix_.col(2) * t.z();
    Eigen::Vector4f diff = rp + yaw;
    range_of(diff, lo, hi);
    if (hi - lo > 1.f) {
        // Shrink yaw until the spread fits: spread is monotonic in the yaw factor, bisect it.
        float a = 0.f, b = 1.f;
        for (int i = 0; i < 20; ++i) {
            const float mid = 0.5f * (a + b);
            Eigen::Vector4f trial = rp + yaw * mid;
            range_of(trial, lo, hi);
            (hi - lo > 1.f ? b : a) = mid;
        }
        diff = rp + yaw * a;
        r.saturated = true;
    }

    range_of(diff, lo, hi);
    float collective = thrust;
    if (collective + hi > 1.f) {
        collective = 1.f - hi;
        r.saturated = true;
    }
    if (collective + lo < 0.f) {
        collective = -lo;
        r.saturated = true;
    }
    r.throttle = (diff.array() + collective).cwiseMax(0.f).cwiseMin(1.f);
    return r;
}

Eigen::Vector4f QuadXMixer::unmix(const Eigen::Vector4f& throttle) const { return inverse_ * throttle; }

}  // namespace control
