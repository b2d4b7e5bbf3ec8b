#pragma once
#include <Eigen/Core>
#include <cstdint>

#include "firmware/modules/following/descent_gate.hpp"
#include "firmware/modules/following/intercept_guidance.hpp"
#include "firmware/modules/tracking/track_prediction.hpp"

namespace following {

// The target follower's state machine (course chapter 5.2):
//   Search   climb to the search height, sweep the gimbal until a detection comes, then keep the
//            camera on it (automatic) until the track is good enough to follow
//   Approach intercept: fly a collision course onto the track at the follow height
//   Follow   hold the follow height over the bed until the descent gate opens
//   Descend  lower the height above the bed while the gate is open, hold it while it is closed
//   Land     the last metres: the same, slower, and the sonar must see the truck below; in the
//            final metre a closed gate is an abort, not a hold (no time left to correct)
//   Abort    climb back to the follow height, still over the track, and try again (counted)
//   Done     landed (land detector) and disarmed
// The horizontal guidance (InterceptGuidance) flies onto where the track says the bed will be
// when the setpoint is used, with the track's velocity as feed-forward; it assumes nothing about
// the truck's speed or path, only the vehicle's own limits.
class FollowerLogic {
public:
    struct Config {
        float search_height_m = 12.f;  // above the take-off level
        float follow_height_m = 6.f;   // above the target
        float land_height_m = 3.0f;    // below this height above the target: Land (sonar-checked)
        float final_height_m = 1.0f;   // below this, a closed gate aborts
        float descend_speed_m_s = 0.6f;
        float land_speed_m_s = 0.8f;
        float approach_radius_m = 1.5f;
        float stale_time_s = 2.5f;
        float var_gate_m2 = 10.f;  // largest horizontal variance followed at all
        // Largest horizontal velocity variance an approach starts on. A young track seen from
        // 50 m (distance noise 10 %: 5 m) had its velocity 7-11 m/s off; flying a 12 m/s
        // intercept on it lost the truck, and the search (which holds its place) waited 350 s
        // for it to come back (6 m/s, seed 25). Until then the camera stays on the truck.
        float var_velocity_gate_m2_s2 = 1.f;
        float sonar_step_m = 0.5f;  // ground minus reading above which something is below
        // The track is predicted to now (the published state may be older) plus this lead.
        // One follower period (0.02 s, the setpoint's life) looked right but measured worse at
        // 6 m/s (touchdown median 0.21 vs 0.14 m over 20 seeds, with the integral): the
        // vehicle already sits slightly ahead of the bed, so no lead by default.
        float lead_time_s = 0.f;
        // Within this height above the tracked bed the landing is committed: in contact the
        // sonar reads nonsense (0.7 m on a 1 m bed), which looked like "ground, truck gone".
        float commit_height_m = 0.4f;
        bool commit_dead_reckoning = true;
        float abort_gate_time_s = 0.2f;  // closed this long in the final metre: abort
        // In the final metre (not yet committed) the track must have been corrected this
        // recently: coasting there, it drifted with the vehicle off the bed and the vehicle went
        // down beside the truck (following at 4.2 m/s, seed 79). Two camera periods at 2 Hz.
        float final_stale_time_s = 1.0f;
        // Committed this long without the land detector's word: something is wrong, go up.
        float commit_timeout_s = 5.f;
        // Committed, lower than this below the tracked bed's top with no contact, and the sonar
        // sees the ground: the bed is not under the vehicle after all, go up before the ground
        // (full mission at 6 m/s without camera latency, seed 68: the track drifted with the
        // vehicle off the bed below the commit height, and it landed on the road). In contact
        // the vehicle's centre is above the bed's top, so the sonar's nonsense there (which
        // the commit is for) never meets this.
        float below_bed_abort_m = 0.15f;
        // Searching with a track that is only uncertain or a few seconds lost, the vehicle flies
        // at the search height to pursue_range_m from where the track says the bed is now, and
        // the camera stays on that prediction, instead of holding its place while the truck
        // drives beyond the camera's 80 m (full mission at 6 m/s: the search waited up to 50 s
        // there, and the far, coasted track was most of the run's tracking error). Nearer, the
        // detections are better (distance noise 10 %) and the velocity is learnt sooner. Not
        // closer than pursue_range_m: the intercept waits for a known velocity
        // (var_velocity_gate), and 30 m moved the landings at 6 m/s (the approach started
        // nearer and sooner, on another stretch of the road): following at 6 m/s, runs losing a
        // capture of the final descent 10 -> 36 of 100; 50 m: 11. A track older than
        // pursue_time_s is no prediction to fly to; 0 m: hold the place, as before. Pursuing any
        // track, with 10 % false detections (SIM_CAM_FALSE) it pursued tracks begun by them, away
        // from the truck, until the battery or the fence ended the flight (2 flyaways and 1 still
        // airborne of 20), and a lost fix near the truck came down under its cab (1 of 20). So
        // only a confirmed track is pursued (Target::confirmed: a run of detections at the
        // camera's rate, which stray detections do not make), and never while the position fix
        // is lost or refused (Inputs::navigation_ok).
        float pursue_range_m = 50.f;
        float pursue_time_s = 10.f;
        float sweep_pitch_rad = -0.5f;
        float sweep_rate_rad_s = 0.5f;
        // Feed the track's acceleration (omega x v of the turn model) forward, so the vehicle
        // turns with the truck instead of waiting for its velocity loop to find the bend.
        bool accel_feed_forward = true;
        // The vehicle's yaw faces the bed (its bearing from the vehicle) whenever the bed is
        // further than release_rad off the vertical, held while it is within hold_rad, and turned
        // no faster than face_rate (a heading step of up to pi, flown at the yaw loop's 1.5 rad/s,
        // pitched the vehicle 0.8 rad and lost the bed more often, 100 seeds: 15 runs instead of
        // 1 at 2 m/s). With the yaw fixed north the bed sat anywhere round the vehicle, often
        // behind it: the two-axis gimbal's yaw (+-pi, no slip ring, 2 rad/s) sat near its stop
        // and, when the bed's bearing crossed the tail, had to turn the long way round with the
        // camera straight down (standard set, 100 seeds: 47 runs lost a capture of the final
        // descent; in 24 of their 53 blind stretches the short way to the bed crossed the stop).
        // Facing it, the bed is ahead and the gimbal's yaw near the middle of its range. Not on
        // the approach: there the heading is held (turned as the bed passed under at the
        // overshoot, the vehicle lost it: following at 2 m/s, 12 of 100 runs searched again and
        // landed 40 s later). Off: the yaw setpoint is 0 (north), as before.
        bool face_target = true;
        // 0.1 / 0.15 (the gimbal's hold) held the heading through most of the descent (the bed
        // 0.05-0.2 m off at 1.5-3 m) and the bed came out in the final metre beside or behind the
        // vehicle; 0.05 / 0.08, 100 seeds: runs losing a capture, following at 4.2 m/s 10 -> 9,
        // full mission at 4.2 m/s 8 -> 5, following at 6 m/s 5 -> 3.
        float face_hold_rad = 0.05f;
        float face_release_rad = 0.08f;
        // The heading turns no faster (0: no limit). 1 rad/s instead of 0.5 (800 runs, the rows that
        // lose captures of the final descent, seeds 1-200): runs losing one 52 -> 39, the bed
        // sooner ahead after the 6 m/s arrival's overshoot.
        float face_rate_rad_s = 1.f;
        InterceptGuidance::Config guidance;
        DescentGate::Config gate;
    };
    struct Target {
        tracking::TrackState track;
        uint64_t timestamp_us = 0;  // the instant the track's state is for
        uint64_t last_correction_us = 0;
        bool initialised = false;
        bool confirmed = false;  // the tracker's word: the truck, not stray detections
    };
    struct Inputs {
        uint64_t now_us = 0;
        Eigen::Vector3f position = Eigen::Vector3f::Zero();
        Eigen::Vector3f velocity = Eigen::Vector3f::Zero();
        Target target;
        float sonar_distance_m = 0.f;
        bool sonar_valid = false;
        bool landed = false;
        bool armed = true;
        // The position fix is trusted: the failsafe raises its navigation condition when the
        // fix is lost or the estimator refuses it. Without it the vehicle's own position (and so
        // every offset from the bed) is a guess: no pursuit, no descent, an abort in the Land
        // phase before the commit (the failsafe's own action follows its hold-off).
        bool navigation_ok = true;
    };
    struct Outputs {
        Eigen::Vector3f setpoint = Eigen::Vector3f::Zero();
        Eigen::Vector3f velocity_ff = Eigen::Vector3f::Zero();
        Eigen::Vector3f accel_ff = Eigen::Vector3f::Zero();  // the bed's, in a bend
        // Committed to the touchdown: the bed turns the vehicle with it, so the yaw is left free
        // (a held yaw fought the turning bed, saturated the motors and lifted it off the edge).
        bool yaw_free = false;
        float yaw_rad = 0.f;  // the yaw setpoint while not yaw_free (face_target)
        float speed_limit_m_s = 0.f;
        bool gimbal_automatic = true;
        float gimbal_pitch_rad = 0.f;
        float gimbal_yaw_rad = 0.f;
        bool request_disarm = false;
        DescentGate::Verdict gate = DescentGate::Verdict::Lost;
    };
    enum class State : uint8_t { Search,
                                 Approach,
                                 Follow,
                                 Descend,
                                 Land,
                                 Abort,
                                 Done };

    void configure(const Config& c);
    void start(uint64_t now_us);
    Outputs update(const Inputs& in);
    State state() const { return state_; }
    static const char* state_name(State s);
    uint32_t aborts() const { return aborts_; }
    float height_above_target() const { return height_; }

private:
    bool fresh(const Inputs& in) const;  // a correction within stale_time
    bool track_good(const Inputs& in) const;
    bool velocity_known(const Inputs& in) const;
    bool pursuing(const Inputs& in) const;  // searching towards the track's prediction
    void enter(State s, uint64_t now_us);
    void abort(uint64_t now_us);
    static float track_age_s(const Inputs& in);  // since the newest detection in the track
    void face(const Eigen::Vector2f& to_bed, float height_m, float dt_s);

    Config config_;
    InterceptGuidance guidance_;
    DescentGate gate_;
    State state_ = State::Search;
    uint64_t search_start_us_ = 0;
    uint64_t last_update_us_ = 0;
    float height_ = 6.f;  // commanded height above the target
    uint32_t aborts_ = 0;
    uint8_t no_truck_samples_ = 0;
    bool committed_ = false;
    bool facing_ = false;  // the bed far enough off the vertical for its bearing to count
    uint64_t committed_at_us_ = 0;
    // The bed at the commit, carried on at its velocity then until the land detector's word.
    Eigen::Vector2f commit_bed_position_ = Eigen::Vector2f::Zero();
    Eigen::Vector2f commit_bed_velocity_ = Eigen::Vector2f::Zero();
    float yaw_sp_ = 0.f;
    float yaw_goal_ = 0.f;  // where the heading turns to, at face_rate
};

// The heading that faces the bed from the vehicle, or held_rad while the bed is close to the
// vertical below the vehicle (its bearing there is the noise of a small offset): facing turns on
// above release_rad off the vertical and off below hold_rad. to_bed: horizontal, vehicle to bed.
// The point pursue_range_m from the bed on the line to the vehicle, or the vehicle's own position
// when it is already that close: where a search flies to keep the bed well in the camera's range.
Eigen::Vector2f pursuit_point(const Eigen::Vector2f& vehicle, const Eigen::Vector2f& bed, float pursue_range_m);

float facing_yaw(const Eigen::Vector2f& to_bed, float height_m, float held_rad, float hold_rad, float release_rad,
                 bool& facing);

}  // namespace following
