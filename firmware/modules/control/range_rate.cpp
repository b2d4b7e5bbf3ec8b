#include "firmware/modules/control/range_rate.hpp"

#include <cmath>

namespace control {

void RangeRate::update(uint64_t time_us, float distance_m, bool valid) {
    if (!valid || !std::isfinite(distance_m)) {
        have_last_ = false;
        have_rate_ = false;
        return;
    }
    if (have_last_ && time_us > last_us_) {
        const float dt = static_cast<float>(time_us - last_us_) * 1e-6f;
        const float step = distance_m - last_m_;
        if (std::fabs(step) > kJumpM) {
            have_rate_ = false;  // an edge: start again from this reading
        } else {
            const float rate = step / dt;
            rate_ = have_rate_ ? rate_ + kSmoothing * (rate - rate_) : rate;
            have_rate_ = true;
        }
    }
    if (time_us != last_us_ || !have_last_) {
        last_us_ = time_us;
        last_m_ = distance_m;
        have_last_ = true;
    }
}

bool RangeRate::fresh(uint64_t now_us) const { return have_rate_ && now_us >= last_us_ && now_us - last_us_ <= kStaleUs; }

}  // namespace control
