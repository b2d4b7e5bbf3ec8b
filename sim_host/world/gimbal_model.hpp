#pragma once
#include <cmath>
#include <cstdint>

#include "hal/gimbal.hpp"

namespace sim {

struct GimbalConfig {
    double rate_rad_s = 2.0;           // slew rate limit of each axis
    double pitch_min_rad = -M_PI / 2;  // straight down
    double pitch_max_rad = 0.5;
    double yaw_limit_rad = M_PI;  // yaw within +-limit (no slip ring)
    double initial_pitch_rad = 0.0;
    double initial_yaw_rad = 0.0;
};

// A two-axis servo gimbal: each axis moves towards its (clamped) command at most rate * dt per
// step. NaN commands are refused and counted.
class GimbalModel {
public:
    explicit GimbalModel(const GimbalConfig& config);

    void command(double pitch_rad, double yaw_rad);
    void step(double dt);

    double pitch() const { return pitch_; }
    double yaw() const { return yaw_; }
    double commanded_pitch() const { return cmd_pitch_; }
    double commanded_yaw() const { return cmd_yaw_; }
    hal::GimbalStatus status(uint64_t now_us) const;
    uint32_t rejected_commands() const { return rejected_; }

private:
    GimbalConfig config_;
    double pitch_, yaw_, cmd_pitch_, cmd_yaw_;
    uint32_t rejected_ = 0;
};

}  // namespace sim
