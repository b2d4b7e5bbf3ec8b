#pragma once
#include <Eigen/Core>

namespace position_control {

// The course's P controller: v = gain * (setpoint - position), then limited in speed.
class PositionController {
public:
    void set_gain(float gain) { gain_ = gain; }
    void set_max_speed(float max_speed_m_s) { max_speed_ = max_speed_m_s; }
    void set_acceptance_radius(float radius_m) { accept_radius_ = radius_m; }
    void set_setpoint(const Eigen::Vector3f& setpoint) { setpoint_ = setpoint; }

    const Eigen::Vector3f& setpoint() const { return setpoint_; }
    float gain() const { return gain_; }

    // Before limiting, as the course derives it.
    Eigen::Vector3f unlimited_command(const Eigen::Vector3f& position) const;

    // P term plus a feed-forward velocity, scaled down as a whole to the speed limit (keeps the
    // direction). speed_limit <= 0 uses the controller's own limit. limited tells whether it cut.
    Eigen::Vector3f command(const Eigen::Vector3f& position, const Eigen::Vector3f& feed_forward,
                            float speed_limit, bool* limited = nullptr) const;

    bool is_goal_reached(const Eigen::Vector3f& position) const;

private:
    Eigen::Vector3f setpoint_ = Eigen::Vector3f::Zero();
    float gain_ = 0.3f;
    float max_speed_ = 5.f;
    float accept_radius_ = 2.f;
};

}  // namespace position_control
