#pragma once
#include <Eigen/Core>

namespace following {

// Horizontal guidance onto a moving target, expressed as what the position controller takes (a
// setpoint, a velocity feed-forward, a speed limit): the feed-forward is the target's own
// velocity, so nothing here assumes how fast the truck drives; on top of it a correction along the
// relative position. Close in, the setpoint is the target itself and the position controller's
// gain closes the gap; farther out the correction's speed is held to what the vehicle can brake
// from within the remaining distance (v = sqrt(2 a d)) and to what its speed limit leaves over
// the target's, so the vehicle flies a collision course (relative velocity along the line of
// sight, the target's motion matched) rather than a tail chase behind where the truck was.
// Close in, an integral of the offset adds what the proportional part leaves: the vehicle's own
// velocity loop falls short of a fast target (drag before its integrator catches up) and a
// constant-velocity track lags a turning one, and at 6 m/s either left the vehicle a steady
// 1-1.5 m behind the bed, outside the descent gate. It only runs within integral_radius_m (far
// out the offset is the approach itself) and is bounded, so it cannot wind up.
// The only limits are the vehicle's: its speed and its acceleration.
class InterceptGuidance {
public:
    struct Config {
        float max_speed_m_s = 12.f;      // the vehicle's horizontal speed limit
        float max_accel_m_s2 = 3.f;      // acceleration spent on closing the gap
        float position_gain_1_s = 0.8f;  // the position controller's gain (POS_GAIN)
        // With the gain 0.8: 0.63 rad/s, damping 0.63. 0.2 (critically damped) was too slow for
        // the truck's speed changes (6 m/s: touchdown median 0.21 m, 0.4: 0.12, 0.8: 0.29 and a
        // timeout; 20 seeds each).
        float integral_gain_1_s2 = 0.4f;
        float integral_radius_m = 3.f;
        float integral_max_m_s = 2.f;  // largest velocity the integral may add
    };
    struct Outputs {
        Eigen::Vector2f setpoint = Eigen::Vector2f::Zero();
        Eigen::Vector2f velocity_ff = Eigen::Vector2f::Zero();
        float speed_limit_m_s = 0.f;
    };

    void configure(const Config& c) { config_ = c; }
    void reset() {
        correction_valid_ = false;
        integral_.setZero();
    }
    const Eigen::Vector2f& integral() const { return integral_; }
    // vehicle: its horizontal position; target_*: the track predicted to the instant the setpoint
    // will be used; dt: time since the previous call (for the acceleration limit).
    Outputs update(const Eigen::Vector2f& vehicle, const Eigen::Vector2f& target_position,
                   const Eigen::Vector2f& target_velocity, float dt);
    // The closing speed allowed at a distance (the brakeable, limit-respecting part).
    float closing_speed(float distance_m, float target_speed_m_s) const;

private:
    Config config_;
    Eigen::Vector2f correction_ = Eigen::Vector2f::Zero();  // the last correction velocity
    Eigen::Vector2f integral_ = Eigen::Vector2f::Zero();    // m/s, the integral's velocity
    bool correction_valid_ = false;
};

}  // namespace following
