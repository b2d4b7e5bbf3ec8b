#pragma once
#include <cstdint>

namespace land_detector {

// Landed from the firmware's own signals, as an autopilot does it (no contact sensor): while armed,
// the vehicle is landed once the commanded thrust is low, it does not move vertically, and its
// vertical acceleration is near zero, all for trigger_time; any of them failing, or a strong
// climb, means airborne at once. Disarmed is landed. Without a navigation solution to trust (the
// Descend failsafe flies on none) the estimator's vertical speed is noise, so there the sonar
// reading the ground right under the skids (ground_seen) is the landing's sign instead: seen with
// a fix 20 times noisier than it says, a vehicle on the ground, tipped, dragged itself 370 m
// because its thrust and its vertical speed never looked quiet.
class LandLogic {
public:
    struct Config {
        float low_thrust = 0.3f;           // normalised collective thrust
        float max_vertical_speed = 0.25f;  // m/s
        float max_vertical_accel = 1.0f;   // m/s^2
        float trigger_time_s = 1.0f;
        float maybe_time_s = 0.3f;
    };
    struct Inputs {
        uint64_t now_us = 0;
        bool armed = false;
        float thrust = 0.f;
        float vertical_speed = 0.f;  // NED, positive down
        float vertical_accel = 0.f;
        bool ground_seen = false;  // the module: in Descend, the sonar's latest reading at the skids' height
    };
    void configure(const Config& c) { config_ = c; }
    void update(const Inputs& in);
    bool landed() const { return landed_; }
    bool maybe_landed() const { return maybe_; }

private:
    Config config_;
    bool landed_ = true;
    bool maybe_ = true;
    bool timing_ = false;
    uint64_t since_us_ = 0;
};

}  // namespace land_detector
