#pragma once
#include <cstdint>

#include "firmware/modules/failsafe/failsafe_policy.hpp"
#include "firmware/msg/mission_phase.hpp"

namespace failsafe {

// Turns what the vehicle knows about itself into the failsafe conditions, raised or not (the
// policy applies the hold-off times). Ages are seconds since the last sample, negative when
// there never was one. Pure logic, so it is tested on scenes.
class ConditionMonitor {
public:
    struct Config {
        float fix_timeout_s = 1.f;       // FS_POS_TMO
        float sonar_timeout_s = 1.f;     // FS_SON_TMO
        float target_timeout_s = 120.f;  // FS_TGT_TMO
        float fence_radius_m = 400.f;    // FS_FENCE_R
        float fence_height_m = 100.f;    // FS_FENCE_ALT
        float tilt_error_rad = 0.8f;     // FS_ATT_ERR
        float battery_low = 0.25f;       // FS_BAT_LOW: share of the energy left
        float battery_critical = 0.10f;  // FS_BAT_CRIT
    };
    struct Inputs {
        msg::MissionPhase phase = msg::MissionPhase::Idle;
        bool airborne = false;
        bool touching_down = false;  // the land detector's maybe-landed: contact, not yet landed
        float fix_age_s = -1.f;
        bool estimator_healthy = false;
        float sonar_age_s = -1.f;
        bool sonar_stuck = false;             // FrozenReading: the same reading to the bit for too long
        bool target_seen_this_phase = false;  // the track corrected since following began
        float target_age_s = -1.f;            // since the track's newest correction
        bool gimbal_reported = false;
        bool gimbal_online = false;
        int can_nodes_lost = 0;            // nodes heard before and silent now
        float distance_from_home_m = 0.f;  // horizontal
        float height_above_home_m = 0.f;
        bool home_set = false;
        float tilt_error_rad = 0.f;  // between the thrust axis and its setpoint's
        bool attitude_setpoint_fresh = false;
        bool battery_reported = false;   // a battery monitor has reported
        float battery_remaining = -1.f;  // its latest share of the energy left (negative: unknown)
        // The mission failed by itself, not because a failsafe ended it (that one acts already).
        bool mission_gave_up = false;
    };

    void configure(const Config& config) { config_ = config; }
    void evaluate(const Inputs& in, bool (&raised)[FailsafePolicy::kCount]) const;

private:
    Config config_;
};

}  // namespace failsafe
