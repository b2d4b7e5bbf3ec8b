#pragma once
#include <Eigen/Core>
#include <cstddef>

namespace position_control {

// A fixed-capacity route: the trajectory controller passes each waypoint on to the position
// controller and moves to the next once it is reached.
class WaypointList {
public:
    static constexpr size_t kCapacity = 16;

    bool add(const Eigen::Vector3f& waypoint);
    void clear();
    void restart() { current_ = 0; }

    size_t count() const { return count_; }
    size_t current_index() const { return current_; }
    bool finished() const { return current_ >= count_; }
    // The waypoint being flown to; the last one once finished (so the vehicle holds there).
    const Eigen::Vector3f& current() const;
    const Eigen::Vector3f& at(size_t i) const { return points_[i]; }

    // Advances while the position is inside the acceptance radius of the current waypoint.
    // Returns true when it advanced.
    bool update(const Eigen::Vector3f& position, float acceptance_radius_m);

private:
    Eigen::Vector3f points_[kCapacity];
    Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();  // what an empty route holds at
    size_t count_ = 0;
    size_t current_ = 0;
};

}  // namespace position_control
