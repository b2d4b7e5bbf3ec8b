#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "sim_host/sitl/options.hpp"

namespace sitl {

// One failsafe condition triggered or cleared, as the firmware's failsafe module recorded it.
struct FailsafeEvent {
    double time_s = 0;
    std::string condition;  // "navigation", "geofence", ...
    std::string action;     // the rule's action when triggered; "cleared" when it cleared
};

struct PhaseResult {
    std::string name;      // "takeoff", "waypoints", "sonar_landing", ...
    bool reached = false;  // the phase started
    bool success = false;
    double start_s = NAN;
    double end_s = NAN;
    std::string detail;  // why it failed, or a short measurement
};

// What one flight produced, measured against the simulator's truth.
struct RunResult {
    uint64_t seed = 0;
    MissionKind mission = MissionKind::Full;
    bool success = false;
    std::string failure_reason;
    // How the run ended, from the truth: success, safe, crash, flyaway, airborne or landed_armed
    // (sitl::Outcome), and why when it is not success.
    std::string outcome = "success";
    std::string outcome_reason;
    std::vector<PhaseResult> phases;
    std::vector<double> waypoint_times_s;     // when each waypoint was passed, in order (those passed)
    double platform_touchdown_error_m = NAN;  // touchdown point to platform centre, horizontal
    // Sonar landing: from the first instant over the search region to the first contact with the
    // platform, and the firmware's centre estimate with its standard deviation (larger axis) when
    // it decided to descend, beside the truth (NaN: not known).
    double platform_arrival_to_touchdown_s = NAN;
    double platform_estimate_north_m = NAN;
    double platform_estimate_east_m = NAN;
    double platform_estimate_sigma_m = NAN;
    double platform_true_north_m = NAN;
    double platform_true_east_m = NAN;
    double platform_estimate_error_m = NAN;  // horizontal, estimate to truth
    double truck_touchdown_offset_m = NAN;   // touchdown point to cargo-bed centre, horizontal
    double tracking_rms_m = NAN;             // filtered target estimate vs truck truth, while the track is valid
    double tracking_rms_near_m = NAN;        // ... at the instants within 10 m of the truck, horizontally
    // Touchdown on the bed: the first contact of the final descent (NaN: no touchdown on the bed).
    double first_detection_to_touchdown_s = NAN;  // from the first detection of the following phase
    double touchdown_relative_speed_m_s = NAN;    // vehicle relative to the bed at that contact
    // Camera captures of the final descent (below the follow height, to that contact) that had the
    // bed's centre inside the image; NaN when there was no such capture or no touchdown on the bed.
    double final_descent_in_view_fraction = NAN;
    int64_t final_descent_captures = -1;  // how many captures that fraction is over (-1: none)
    int64_t aborted_descents = -1;        // the firmware follower's count (-1: not known)
    double hover_max_error_m = NAN;       // hover mission: worst distance from the hold point
    // The navigation estimate the controller flew on against the truth (NaN: not known, as in HIL).
    // Attitude error: rotation vector in NED, q_true = exp(dtheta) * q_est; tilt its N, E part.
    double est_tilt_rms_rad = NAN;
    double est_tilt_max_rad = NAN;
    double est_yaw_rms_rad = NAN;
    double est_yaw_max_rad = NAN;
    double est_pos_rms_m = NAN;
    double est_pos_max_m = NAN;
    double est_vel_rms_m_s = NAN;
    double est_vel_max_m_s = NAN;
    // Mean NEES (e^T P^-1 e, 3 dof) of the estimator_status horizon state; NaN when never published.
    double nees_attitude_mean = NAN;
    double nees_velocity_mean = NAN;
    double nees_position_mean = NAN;
    uint64_t nees_attitude_samples = 0;
    uint64_t nees_velocity_samples = 0;
    uint64_t nees_position_samples = 0;
    // Mean NIS of each measurement type over the flight, as the filter reports it in
    // estimator_status (3 dof for the fix's position and velocity, 1 for the heading); NaN when
    // never published. Consistent: 3, 3, 1.
    double nis_position_mean = NAN;
    double nis_velocity_mean = NAN;
    double nis_heading_mean = NAN;
    uint32_t accel_clipped = 0;  // IMU samples with an accelerometer axis at its range
    // The flight battery at the end, from the simulator's truth (SIM_BAT_*).
    double battery_used_mah = NAN;
    double battery_charge_left = NAN;      // state of charge, 0..1
    double battery_lowest_v = NAN;         // terminal voltage under load
    bool battery_cut_off = false;          // the ESCs' low-voltage cut-off stopped the motors
    std::vector<FailsafeEvent> failsafes;  // in order; what the vehicle did about each
    // With CAN faults planned (SIM_CAN_*): what the bus did to the frames, and the transfers the
    // flight controller's node saw in part and abandoned (bad CRC, lost frames, timeouts).
    struct CanFaultFigures {
        bool planned = false;
        uint64_t delivered = 0;
        uint64_t dropped = 0;
        uint64_t corrupted_retransmitted = 0;
        uint64_t corrupted_delivered = 0;
        uint64_t flushed_bus_off = 0;
        uint64_t babble = 0;
        uint32_t fc_abandoned_transfers = 0;
        uint32_t fc_bad_crc = 0;
    } can;
    // With a sensor fault set (SIM_POS_*_S, SIM_SON_DROP/SPIKE/STUCK_S, SIM_CAM_MISS/FALSE): what
    // the faults did, beside the camera's captures and the detections it delivered.
    struct SensorFaultFigures {
        bool planned = false;
        uint64_t fixes_lost = 0;
        uint64_t sonar_dropouts = 0;
        uint64_t sonar_spikes = 0;
        uint64_t camera_captures = 0;
        uint64_t camera_detections = 0;
        uint64_t camera_missed = 0;
        uint64_t camera_false = 0;
    } sensor_faults;
    // HIL: the board's main-stack high-water mark after the flight, and the stack's size (0: not known).
    uint32_t stack_high_water_bytes = 0;
    uint32_t stack_size_bytes = 0;
    double sim_time_s = 0;
    double wall_time_s = 0;
    uint64_t ticks = 0;
    double real_time_factor() const { return wall_time_s > 0 ? sim_time_s / wall_time_s : 0; }
};

// Human summary of one run (several lines).
std::string format_summary(const RunResult& r);
// The same as one JSON object on one line.
std::string format_json(const RunResult& r);
// A batch: one row per seed, then the success rate of each phase.
std::string format_batch_table(const std::vector<RunResult>& runs);
// Escapes a string for a JSON string literal (quotes included).
std::string json_string(const std::string& s);

}  // namespace sitl
