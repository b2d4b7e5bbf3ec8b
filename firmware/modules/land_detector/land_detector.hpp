#pragma once
#include <cstdint>

namespace land_detector {

// Decides "landed" from the firmware's own signals only, as an autopilot must (a sonar cannot
// see the last centimetres and there is no contact switch): the controller asks for little
// thrust, the vehicle does not move vertically, and its acceleration is steady. All of it for
// a trigger time; any violation restarts the clock. Horizontal speed is not a condition: a
// vehicle landed on a moving truck travels with it.
class LandDetector {
public:
    struct Config {
        float max_thrust = 0.30f;        // normalised collective thrust, below hover (about 0.5)
        float max_climb_rate_m_s = 0.25f;
        float max_accel_change_m_s2 = 1.5f;  // |a - low-passed a|
        float trigger_time_s = 0.8f;
    };
    struct Input {
        uint64_t timestamp_us = 0;
        bool armed = false;
        float thrust = 0.f;
        float vertical_velocity_m_s = 0.f;
        float acceleration_m_s2[3] = {};
    };
    struct Output {
        bool maybe_landed = false;
        bool landed = false;
    };

    void configure(const Config& c) { config_ = c; }
    Output update(const Input& in);

private:
    Config config_;
    float accel_lp_[3] = {};
    bool have_lp_ = false;
    uint64_t since_us_ = 0;
    bool holding_ = false;
    uint64_t last_us_ = 0;
};

}  // namespace land_detector
