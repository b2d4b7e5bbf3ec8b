#include "firmware/modules/detection/bed_plane.hpp"

#include <cmath>

namespace detection {

bool BedPlane::observe(const Reading& r) {
    if (!r.sonar_valid || !r.track_valid || !(r.cos_tilt > 0.5f) || !std::isfinite(r.sonar_distance_m) ||
        !std::isfinite(r.vehicle_down_m) || !std::isfinite(r.track_down_m))
        return false;
    if (!(r.track_offset_m <= config_.radius_m) || !(r.sonar_distance_m <= config_.max_range_m)) return false;
    const float vertical = r.sonar_distance_m * r.cos_tilt;
    const float above_ground = -r.vehicle_down_m;
    if (above_ground - vertical < config_.ground_step_m) return false;  // the ground, not the truck
    const float bed_down = r.vehicle_down_m + vertical;
    const float gate = std::fmin(config_.max_step_m, config_.gate_sigmas * std::sqrt(r.track_var_down_m2 + var_m2()));
    if (!(std::fabs(bed_down - r.track_down_m) <= gate)) {
        ++refused_;  // the cab, or the track's height is not the bed's yet
        return false;
    }
    sum_ += bed_down;
    ++samples_;
    return true;
}

}  // namespace detection
