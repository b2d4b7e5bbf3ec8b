#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "firmware/modules/gimbal/pointing.hpp"

namespace gimbal {

// Keeps the gimbal yaw still while the target is near nadir. There point_at's yaw is the azimuth
// of a small, noisy horizontal offset: it swings by up to pi when the truck passes under the
// vehicle, and the yaw servo (SIM_GMB_RATE 2 rad/s, no wrap past +-pi) cannot follow, so the
// truck left the image. Near nadir the yaw barely matters: with the yaw held, the pitch tilts the
// camera towards the target's projection on the held yaw plane (past -pi/2 when it is behind:
// over nadir where the gimbal tilts so far, else clamped to straight down), and the camera misses
// the target by at most its angle from nadir (with a stop at -pi/2), inside the
// half field of view (0.39 rad vertically at HFOV 1 rad, 640x480). The hold starts below
// hold_rad and ends above release_rad (hysteresis against chatter).
class YawHold {
public:
    struct Config {
        float hold_rad = 0.25f;
        float release_rad = 0.35f;
    };
    void configure(const Config& c) { config_ = c; }
    // direction: vehicle to target, NED; direct: point_at's solution; current_yaw: last command.
    GimbalAngles choose(const Eigen::Vector3f& direction_ned, const Eigen::Quaternionf& q_body_to_ned,
                        const GimbalAngles& direct, float current_yaw_rad);
    bool holding() const { return holding_; }
    void reset() { holding_ = false; }

private:
    Config config_;
    bool holding_ = false;
};

}  // namespace gimbal
