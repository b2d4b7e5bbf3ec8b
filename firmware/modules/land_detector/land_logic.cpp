#include "firmware/modules/land_detector/land_logic.hpp"

#include <cmath>

namespace land_detector {

void LandLogic::update(const Inputs& in) {
    if (!in.armed) {
        landed_ = maybe_ = true;
        timing_ = false;
        return;
    }
    const bool quiet = in.ground_seen ||
                       (in.thrust < config_.low_thrust && std::fabs(in.vertical_speed) < config_.max_vertical_speed &&
                        std::fabs(in.vertical_accel) < config_.max_vertical_accel);
    if (!quiet) {
        landed_ = maybe_ = false;
        timing_ = false;
        return;
    }
    if (!timing_) {
        timing_ = true;
        since_us_ = in.now_us;
    }
    const float held_s = static_cast<float>(in.now_us - since_us_) * 1e-6f;
    maybe_ = held_s >= config_.maybe_time_s;
    landed_ = held_s >= config_.trigger_time_s;
}

}  // namespace land_detector
