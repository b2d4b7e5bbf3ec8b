#include "firmware/modules/position_control/waypoint_list.hpp"

namespace position_control {

bool WaypointList::add(const Eigen::Vector3f& waypoint) {
    if (count_ >= kCapacity || !waypoint.allFinite()) return false;
    points_[count_++] = waypoint;
    return true;
}

void WaypointList::clear() {
    count_ = 0;
    current_ = 0;
}

const Eigen::Vector3f& WaypointList::current() const {
    if (count_ == 0) return origin_;
    return points_[current_ < count_ ? current_ : count_ - 1];
}

bool WaypointList::update(const Eigen::Vector3f& position, float acceptance_radius_m) {
    if (finished()) return false;
    if ((points_[current_] - position).norm() > acceptance_radius_m) return false;
    ++current_;
    return true;
}

}  // namespace position_control
