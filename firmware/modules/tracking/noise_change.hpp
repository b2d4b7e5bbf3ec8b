#pragma once
#include <Eigen/Core>
#include <cmath>

namespace tracking {

// True when any component differs by more than the tolerance: parameters are floats, so the
// tracker re-discretises on a real change, never on rounding (the course's FLT_EPSILON rule,
// scaled to the magnitude so large values compare sensibly too).
template <int M>
bool noise_changed(const Eigen::Matrix<float, M, 1>& a, const Eigen::Matrix<float, M, 1>& b,
                   float relative_tolerance) {
    for (int i = 0; i < M; ++i) {
        const float scale = std::fmax(1.f, std::fmax(std::fabs(a(i)), std::fabs(b(i))));
        if (!(std::fabs(a(i) - b(i)) <= relative_tolerance * scale)) return true;
    }
    return false;
}

}  // namespace tracking
