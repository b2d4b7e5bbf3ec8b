#include "firmware/modules/sonar_landing/fall_odds.hpp"

#include <cmath>

namespace sonar_landing {

float premature_fall_sigma(float mean_m, float sd_m, float threshold_m, float chord_m) {
    if (!(sd_m > 0.f) || !(chord_m > 0.f)) return 0.f;
    constexpr float kPerSigma = 0.12f;  // m of error a unit of margin less
    constexpr float kClear = 3.f;       // margin (in sd) past which falls come on time
    constexpr float kMost = 0.45f;
    const float z = (mean_m - threshold_m) / sd_m;
    const float uniform = chord_m / std::sqrt(3.f);
    return std::fmin(std::fmin(std::fmax(kPerSigma * (kClear - z), 0.f), kMost), uniform);
}

}  // namespace sonar_landing
