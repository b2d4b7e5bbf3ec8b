#pragma once

namespace core {

constexpr float kPi = 3.14159265358979f;
constexpr float kHalfPi = 0.5f * kPi;

// The same angle in [-pi, pi] (headings, yaw steps, innovations of an angle).
inline float wrap_pi(float a) {
    while (a > kPi) a -= 2.f * kPi;
    while (a < -kPi) a += 2.f * kPi;
    return a;
}

}  // namespace core
