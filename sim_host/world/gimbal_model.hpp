#pragma once
#include <cmath>
#include <cstdint>

#include "hal/gimbal.hpp"
#include "sim_host/world/fault_window.hpp"
#include "sim_host/world/profiled.hpp"

namespace sim {

struct GimbalConfig {
    double rate_rad_s = 2.0;  // slew rate limit of each axis
    // 30 degrees past straight down (-pi/2): tilted over nadir the camera looks behind the yaw's
    // plane, so a bed that passes under the vehicle is followed by the pitch while the yaw, at
    // its slew rate, comes round (a stop at -pi/2 left the camera looking straight down, away
    // from a bed behind it, and lost it in the last metre of a landing).
    double pitch_min_rad = -2 * M_PI / 3;
    double pitch_max_rad = 0.5;
    double yaw_limit_rad = M_PI;  // yaw within +-limit (no slip ring)
    double initial_pitch_rad = 0.0;
    double initial_yaw_rad = 0.0;
    // Faults (off by default): offline, the gimbal stops answering on the bus (status says so;
    // the SITL and HIL silence its CAN node: no status, no heartbeat, commands unheard); stuck,
    // its servos hold their angles whatever they are told.
    FaultWindow offline;
    FaultWindow stuck;
};

// A two-axis servo gimbal: each axis moves towards its (clamped) command at most rate * dt per
// step. NaN commands are refused and counted. Offline it neither hears commands nor moves.
class GimbalModel {
public:
    explicit GimbalModel(const GimbalConfig& config);

    void command(double pitch_rad, double yaw_rad);
    // One step of the servos, at simulation time t_s (the faults' windows are on that clock).
    SIM_PROFILED void step(double dt, double t_s);

    double pitch() const { return pitch_; }
    double yaw() const { return yaw_; }
    double commanded_pitch() const { return cmd_pitch_; }
    double commanded_yaw() const { return cmd_yaw_; }
    // online is false while the gimbal is offline.
    hal::GimbalStatus status(uint64_t now_us) const;
    uint32_t rejected_commands() const { return rejected_; }

private:
    GimbalConfig config_;
    double pitch_, yaw_, cmd_pitch_, cmd_yaw_;
    uint32_t rejected_ = 0;
};

}  // namespace sim
