#pragma once
#include <Eigen/Core>
#include <cstdint>

namespace following {

// The target follower's state machine (course chapter 5.2):
//   Search   climb to the search height, sweep the gimbal until a detection comes, then keep the
//            camera on it (automatic) until the track is good enough to follow
//   Approach fly above the target at the follow height, target velocity as feed-forward
//   Follow   stay above it until the track has been good and close for follow_time
//   Descend  lower the height above the target gradually, still following
//   Land     the last metres: keep descending, the sonar must see the truck below
//   Abort    the sonar saw no truck (or the track went stale) low down: climb, then search
//   Done     landed (land detector) and disarmed
// The track is "good" when its newest correction is fresh and its position variance is under the
// gate; low down the camera is unreliable (the truck fills the image), so there the sonar decides.
class FollowerLogic {
public:
    struct Config {
        float search_height_m = 12.f;   // above the take-off level
        float follow_height_m = 6.f;    // above the target
        float land_height_m = 3.0f;     // below this height above the target: Land (sonar-checked)
        float descend_speed_m_s = 0.6f;
        float land_speed_m_s = 0.8f;
        float approach_radius_m = 1.5f;
        float follow_time_s = 3.f;
        float stale_time_s = 2.5f;
        float var_gate_m2 = 10.f;
        float sonar_step_m = 0.5f;      // ground minus reading above which something is below
        float max_speed_m_s = 8.f;
        // The truck drives 2 m/s +-25 %: a faster velocity estimate is a tracker transient (a bad
        // detection), and following it tilts the vehicle so far that the camera loses the truck.
        float target_speed_max_m_s = 3.5f;
        float catch_up_speed_m_s = 2.5f;  // speed above the target's allowed while over it
        // The reference followed is the track smoothed: the tracker's velocity jumps at each 2 Hz
        // correction, and stepping the feed-forward made the vehicle rock by +-0.4 rad, which
        // swung the camera off the truck. The truck turns slowly (50 m radius), so a second-scale
        // smoothing costs little lag; the reference is predicted with its own velocity meanwhile.
        float smooth_velocity_s = 1.5f;
        // Within this height above the tracked bed the landing is committed: in contact the
        // sonar reads nonsense (0.7 m on a 1 m bed), which looked like "ground, truck gone".
        float commit_height_m = 0.4f;
        float smooth_position_s = 1.0f;
        float sweep_pitch_rad = -0.5f;
        float sweep_rate_rad_s = 0.5f;
    };
    struct Target {
        Eigen::Vector3f position = Eigen::Vector3f::Zero();
        Eigen::Vector3f velocity = Eigen::Vector3f::Zero();
        Eigen::Vector3f var_position = Eigen::Vector3f::Constant(1e6f);
        uint64_t last_correction_us = 0;
        bool initialised = false;
    };
    struct Inputs {
        uint64_t now_us = 0;
        Eigen::Vector3f position = Eigen::Vector3f::Zero();
        Target target;
        float sonar_distance_m = 0.f;
        bool sonar_valid = false;
        bool landed = false;
        bool armed = true;
    };
    struct Outputs {
        Eigen::Vector3f setpoint = Eigen::Vector3f::Zero();
        Eigen::Vector3f velocity_ff = Eigen::Vector3f::Zero();
        float speed_limit_m_s = 0.f;
        bool gimbal_automatic = true;
        float gimbal_pitch_rad = 0.f;
        float gimbal_yaw_rad = 0.f;
        bool request_disarm = false;
    };
    enum class State : uint8_t { Search, Approach, Follow, Descend, Land, Abort, Done };

    void configure(const Config& c) { config_ = c; }
    void start(uint64_t now_us);
    Outputs update(const Inputs& in);
    State state() const { return state_; }
    static const char* state_name(State s);
    uint32_t aborts() const { return aborts_; }
    float height_above_target() const { return height_; }

private:
    bool fresh(const Inputs& in) const;  // a correction within stale_time
    bool track_good(const Inputs& in) const;
    void enter(State s, uint64_t now_us);

    Config config_;
    State state_ = State::Search;
    uint64_t state_since_us_ = 0;
    uint64_t search_start_us_ = 0;
    uint64_t last_update_us_ = 0;
    float height_ = 5.f;  // commanded height above the target
    void smooth(const Target& target, float dt);
    Eigen::Vector3f ref_position_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f ref_velocity_ = Eigen::Vector3f::Zero();
    bool ref_valid_ = false;
    uint32_t aborts_ = 0;
    uint8_t no_truck_samples_ = 0;
};

}  // namespace following
