#include "firmware/modules/position_control/position_controller.hpp"

namespace position_control {

Eigen::Vector3f PositionController::unlimited_command(const Eigen::Vector3f& position) const {
    return gain_ * (setpoint_ - position);
}

Eigen::Vector3f PositionController::command(const Eigen::Vector3f& position, const Eigen::Vector3f& feed_forward,
                                            float speed_limit, bool* limited) const {
    const float limit = speed_limit > 0.f ? speed_limit : max_speed_;
    Eigen::Vector3f v = unlimited_command(position) + feed_forward;
    const float speed = v.norm();
    const bool cut = speed > limit;
    if (cut) v *= limit / speed;
    if (limited) *limited = cut;
    return v;
}

bool PositionController::is_goal_reached(const Eigen::Vector3f& position) const {
    return (setpoint_ - position).norm() <= accept_radius_;
}

}  // namespace position_control
