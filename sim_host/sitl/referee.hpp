#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim_host/sitl/estimation_score.hpp"
#include "sim_host/sitl/outcome.hpp"
#include "sim_host/sitl/run_result.hpp"
#include "sim_host/world/profiled.hpp"

namespace sitl {

// What the referee sees each tick: the simulator's truth, never the firmware's beliefs, plus the
// firmware's own tracker output and navigation estimate (to score them against the truth).
struct RefereeInput {
    double t_s = 0;
    Eigen::Vector3d position_ned = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity_ned = Eigen::Vector3d::Zero();
    Eigen::Quaterniond attitude_ned = Eigen::Quaterniond::Identity();  // body FRD -> NED
    bool armed = false;
    bool touching_ground = false;
    bool touching_platform = false;
    bool touching_truck_bed = false;
    bool touching_truck_cab = false;
    Eigen::Vector3d platform_centre_ned = Eigen::Vector3d::Zero();  // top face centre
    Eigen::Vector3d truck_bed_centre_ned = Eigen::Vector3d::Zero();
    double truck_yaw_rad = 0;
    bool tracker_valid = false;  // the firmware has a filtered estimate worth scoring
    Eigen::Vector3d tracker_position_ned = Eigen::Vector3d::Zero();
    Eigen::Vector3d truck_position_ned = Eigen::Vector3d::Zero();  // the point the tracker estimates: the bed's top centre
    Eigen::Vector3d truck_velocity_ned = Eigen::Vector3d::Zero();  // the bed's (the truck is rigid, yawing slowly)
    // The simulated camera: a capture fell in this tick, and whether the bed's centre projected
    // inside its image then (from the true pose and gimbal angles, whatever the range); a
    // detection of the truck came out of it in this tick.
    bool camera_capture = false;
    bool truck_in_view = false;
    bool camera_detection = false;
    // The firmware follower's count of aborted descents (its phase report); negative: not known.
    int follower_aborts = -1;
    // The firmware's sonar landing, once it has decided to descend: its platform centre estimate
    // (NED) and that estimate's standard deviation (the larger axis).
    bool sonar_descending = false;
    Eigen::Vector2d sonar_centre_estimate = Eigen::Vector2d::Zero();
    double sonar_centre_sigma_m = NAN;
    NavigationEstimate estimate;  // both flags false where the firmware's estimate is not known (HIL)
    bool horizon_fresh = false;   // an estimator_status was published since the previous tick
    HorizonEstimate horizon;
};

struct RefereeConfig {
    std::vector<Eigen::Vector3d> waypoints;
    double acceptance_radius_m = 2.0;
    double settle_speed_m_s = 0.3;  // at rest on a surface
    double settle_time_s = 1.0;     // ... for this long, disarmed, counts as landed
    double hover_settle_s = 8.0;    // hover: ignore the climb
    // The follower's height above the bed (FOL_HEIGHT): the final descent is the stretch from the
    // last instant at or above it (less a margin for the height hold's ripple) to touchdown.
    double follow_height_m = 6.0;
    double follow_height_margin_m = 0.2;
    double near_radius_m = 10.0;  // tracking_rms_near_m: vehicle this close to the truck, horizontally
    // The sonar landing's search region (SL_AREA_*): arrival is the first instant over it.
    Eigen::Vector2d search_region_centre = Eigen::Vector2d(0.0, 100.0);
    double search_region_size_m = 3.0;
    OutcomeLimits outcome;  // crash, flyaway (SIM_FENCE_RAD, SIM_CRASH_*)
};

// Judges a flight from the truth: waypoints passed in order (within the acceptance radius),
// touchdowns (where, on what), and the tracking error. Phases are recorded as events happen, so
// the result does not depend on what the firmware claims.
class Referee {
public:
    Referee(MissionKind mission, const RefereeConfig& config);

    SIM_PROFILED void observe(const RefereeInput& in);
    // Whether observe(in) reads in's truck fields (truck_*): on the truck, with a valid track,
    // or in the following phase before the touchdown; otherwise they may be left unfilled (the
    // truck's state is a tenth of a SITL tick's work when worked out every tick).
    bool reads_truck(const RefereeInput& in) const;
    // The mission's own success criterion is met: the run may stop.
    bool finished() const { return finished_; }
    // A failure that cannot be recovered (crash, landed in the wrong place).
    bool failed() const { return failed_; }

    // Fills phases, touchdown and tracking numbers, success and reason, and the outcome.
    void fill(RunResult& result, bool timed_out) const;

    size_t waypoints_passed() const { return next_waypoint_; }
    // The navigation errors of the latest observed instant (for the CSV log).
    const EstimationErrors& estimation_errors() const { return estimation_.last(); }

private:
    enum class Surface { None,
                         Ground,
                         Platform,
                         TruckBed,
                         TruckCab };
    void on_landed(const RefereeInput& in, Surface s);
    bool in_following_phase() const;
    void observe_descent(const RefereeInput& in);

    MissionKind mission_;
    RefereeConfig config_;
    size_t next_waypoint_ = 0;
    std::vector<double> waypoint_times_;
    bool airborne_seen_ = false;
    double takeoff_time_ = NAN;
    double first_time_ = NAN;
    double last_time_ = 0;
    Surface resting_on_ = Surface::None;
    double rest_start_ = NAN;
    bool platform_landed_ = false;
    double platform_land_time_ = NAN;
    double platform_error_ = NAN;
    double region_arrival_time_ = NAN;
    double platform_contact_time_ = NAN;
    bool descent_estimate_seen_ = false;
    Eigen::Vector2d descent_estimate_ = Eigen::Vector2d::Zero();
    double descent_sigma_ = NAN;
    Eigen::Vector2d descent_truth_ = Eigen::Vector2d::Zero();
    bool truck_landed_ = false;
    double truck_land_time_ = NAN;
    double truck_offset_ = NAN;
    double leave_platform_time_ = NAN;
    double tracking_sq_sum_ = 0;
    long tracking_samples_ = 0;
    double tracking_near_sq_sum_ = 0;
    long tracking_near_samples_ = 0;
    double first_detection_time_ = NAN;  // in the target-following phase
    // The descent under way (reset whenever the vehicle is back at the follow height): camera
    // captures in it, those that had the bed in view, and its first contact with the bed.
    long descent_captures_ = 0;
    long descent_in_view_ = 0;
    double descent_contact_time_ = NAN;
    double descent_contact_speed_ = NAN;  // vehicle relative to the bed, at that contact
    int follower_aborts_ = -1;
    Eigen::Vector3d hover_point_ = Eigen::Vector3d::Zero();
    bool hover_point_set_ = false;
    double hover_max_error_ = NAN;
    EstimationScore estimation_;
    OutcomeJudge outcome_;
    bool finished_ = false;
    bool failed_ = false;
    std::string failure_;
};

}  // namespace sitl
