#include "firmware/modules/failsafe/return_planner.hpp"

#include <cmath>

namespace failsafe {
namespace {
// Close enough to the return height to turn for home: the position loop settles within it.
constexpr float kHeightToleranceM = 0.5f;
}  // namespace

void ReturnPlanner::start(const Eigen::Vector3f& position, const Eigen::Vector3f& home, const Config& config) {
    config_ = config;
    home_ = home;
    // NED: up is negative z; the higher of "where it is" and "the return height" is the smaller z.
    climb_to_ = Eigen::Vector3f(position.x(), position.y(), std::fmin(position.z(), home.z() - config.height_m));
    stage_ = Stage::Climb;
}

ReturnPlanner::Output ReturnPlanner::update(const Eigen::Vector3f& position) {
    if (stage_ == Stage::Climb && std::fabs(position.z() - climb_to_.z()) < kHeightToleranceM) stage_ = Stage::Transit;
    const Eigen::Vector3f over_home(home_.x(), home_.y(), climb_to_.z());
    if (stage_ == Stage::Transit && (over_home - position).head<2>().norm() < config_.arrive_radius_m) {
        stage_ = Stage::Land;
    }
    Output out;
    out.stage = stage_;
    out.max_speed_m_s = config_.speed_m_s;
    out.position_m = stage_ == Stage::Climb ? climb_to_ : over_home;
    return out;
}

}  // namespace failsafe
