#include "sim_host/sitl/referee.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sitl {
namespace {

double horizontal(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

std::string fmt(const char* f, double a, double b = 0) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), f, a, b);
    return buf;
}

}  // namespace

Referee::Referee(MissionKind mission, const RefereeConfig& config)
    : mission_(mission), config_(config), waypoint_times_(config.waypoints.size(), NAN), outcome_(config.outcome) {}

void Referee::observe(const RefereeInput& in) {
    if (std::isnan(first_time_)) first_time_ = in.t_s;
    last_time_ = in.t_s;
    outcome_.observe(in);
    bool touching = in.touching_ground || in.touching_platform || in.touching_truck_bed || in.touching_truck_cab;
    // Airborne: off every surface and half a metre up (a vehicle resting on the ground may be
    // out of contact for a step or two).
    if (!touching && !airborne_seen_ && in.position_ned.z() < -0.5) {
        airborne_seen_ = true;
        takeoff_time_ = in.t_s;
    }

    // Waypoints count only in order, and only for the missions that fly them.
    if ((mission_ == MissionKind::Full || mission_ == MissionKind::Waypoints) &&
        next_waypoint_ < config_.waypoints.size() &&
        (in.position_ned - config_.waypoints[next_waypoint_]).norm() <= config_.acceptance_radius_m) {
        waypoint_times_[next_waypoint_] = in.t_s;
        ++next_waypoint_;
        if (mission_ == MissionKind::Waypoints && next_waypoint_ == config_.waypoints.size()) finished_ = true;
    }

    const bool searches = mission_ == MissionKind::SonarLanding || mission_ == MissionKind::Full;
    if (searches && std::isnan(region_arrival_time_) && !platform_landed_ && airborne_seen_) {
        // Over the region: within its square (at least a metre each way for a point region).
        const double half = std::max(0.5 * config_.search_region_size_m, 1.0);
        if (std::fabs(in.position_ned.x() - config_.search_region_centre.x()) <= half &&
            std::fabs(in.position_ned.y() - config_.search_region_centre.y()) <= half)
            region_arrival_time_ = in.t_s;
    }
    if (searches && std::isnan(platform_contact_time_) && in.touching_platform) platform_contact_time_ = in.t_s;
    if (in.sonar_descending && !descent_estimate_seen_) {
        descent_estimate_seen_ = true;
        descent_estimate_ = in.sonar_centre_estimate;
        descent_sigma_ = in.sonar_centre_sigma_m;
        descent_truth_ = in.platform_centre_ned.head<2>();
    }

    if (platform_landed_ && std::isnan(leave_platform_time_) && !in.touching_platform) leave_platform_time_ = in.t_s;

    TruthSample truth;
    truth.time_us = static_cast<uint64_t>(std::llround(in.t_s * 1e6));
    truth.attitude = in.attitude_ned;
    truth.position_ned = in.position_ned;
    truth.velocity_ned = in.velocity_ned;
    estimation_.observe(truth, in.estimate, in.horizon_fresh ? &in.horizon : nullptr);

    // Standing on the bed the camera is nearer it than its minimum range: the track only coasts
    // until the run ends, and that is not tracking; those instants are not scored.
    if (in.tracker_valid && !in.touching_truck_bed) {
        double e = (in.tracker_position_ned - in.truck_position_ned).norm();
        tracking_sq_sum_ += e * e;
        ++tracking_samples_;
        if (horizontal(in.position_ned, in.truck_position_ned) <= config_.near_radius_m) {
            tracking_near_sq_sum_ += e * e;
            ++tracking_near_samples_;
        }
    }
    if (in.follower_aborts > follower_aborts_) follower_aborts_ = in.follower_aborts;
    if (in.camera_detection && std::isnan(first_detection_time_) && in_following_phase()) first_detection_time_ = in.t_s;
    observe_descent(in);

    if (mission_ == MissionKind::Hover && airborne_seen_ && in.t_s - takeoff_time_ >= config_.hover_settle_s) {
        if (!hover_point_set_) {
            hover_point_ = in.position_ned;
            hover_point_set_ = true;
            hover_max_error_ = 0;
        }
        double e = (in.position_ned - hover_point_).norm();
        if (e > hover_max_error_) hover_max_error_ = e;
    }

    // A touchdown counts once the vehicle has rested, disarmed, on one surface for a while.
    Surface s = in.touching_truck_bed ? Surface::TruckBed
              : in.touching_truck_cab ? Surface::TruckCab
              : in.touching_platform  ? Surface::Platform
              : in.touching_ground    ? Surface::Ground
                                      : Surface::None;
    bool at_rest = s != Surface::None && !in.armed && airborne_seen_ &&
                   (s == Surface::TruckBed || in.velocity_ned.norm() < config_.settle_speed_m_s);
    if (!at_rest || s != resting_on_) {
        resting_on_ = at_rest ? s : Surface::None;
        rest_start_ = at_rest ? in.t_s : NAN;
        return;
    }
    if (in.t_s - rest_start_ >= config_.settle_time_s) on_landed(in, s);
}

bool Referee::reads_truck(const RefereeInput& in) const {
    // The outcome's speeds relative to the bed, the touchdown, the tracking error.
    if (in.touching_truck_bed || in.touching_truck_cab || in.tracker_valid) return true;
    if (truck_landed_) return false;
    // The descent's figures, in the following phase as observe(in) will find it: takeoff and
    // leaving the platform are noticed there before the descent is judged.
    const bool touching = in.touching_ground || in.touching_platform;
    if (mission_ == MissionKind::TargetFollowing) return airborne_seen_ || (!touching && in.position_ned.z() < -0.5);
    return mission_ == MissionKind::Full &&
           (std::isfinite(leave_platform_time_) || (platform_landed_ && !in.touching_platform));
}

bool Referee::in_following_phase() const {
    if (mission_ == MissionKind::TargetFollowing) return airborne_seen_;
    return mission_ == MissionKind::Full && std::isfinite(leave_platform_time_);
}

void Referee::observe_descent(const RefereeInput& in) {
    if (truck_landed_ || !in_following_phase()) return;
    const double height = in.truck_bed_centre_ned.z() - in.position_ned.z();  // above the bed's top
    if (height >= config_.follow_height_m - config_.follow_height_margin_m) {
        descent_captures_ = 0;
        descent_in_view_ = 0;
        descent_contact_time_ = NAN;
        descent_contact_speed_ = NAN;
        return;
    }
    if (!std::isnan(descent_contact_time_)) return;  // touched down: what follows is not the descent
    if (in.camera_capture) {
        ++descent_captures_;
        if (in.truck_in_view) ++descent_in_view_;
    }
    if (in.touching_truck_bed) {
        descent_contact_time_ = in.t_s;
        descent_contact_speed_ = (in.velocity_ned - in.truck_velocity_ned).norm();
    }
}

void Referee::on_landed(const RefereeInput& in, Surface s) {
    if (s == Surface::Platform && !platform_landed_) {
        platform_landed_ = true;
        platform_land_time_ = in.t_s;
        platform_error_ = horizontal(in.position_ned, in.platform_centre_ned);
        if (mission_ == MissionKind::SonarLanding) finished_ = true;
    } else if (s == Surface::TruckBed && !truck_landed_) {
        truck_landed_ = true;
        truck_land_time_ = in.t_s;
        truck_offset_ = horizontal(in.position_ned, in.truck_bed_centre_ned);
        if (mission_ == MissionKind::TargetFollowing || mission_ == MissionKind::Full) finished_ = true;
    } else if (s == Surface::Ground && !failed_ && mission_ != MissionKind::Hover && mission_ != MissionKind::Waypoints) {
        failed_ = true;
        failure_ = fmt("landed on the ground at (%.1f, %.1f)", in.position_ned.x(), in.position_ned.y());
    } else if (s == Surface::TruckCab && !failed_) {
        failed_ = true;
        failure_ = "landed on the truck's cab, not its bed";
    }
}

void Referee::fill(RunResult& r, bool timed_out) const {
    r.phases.clear();
    bool flies_waypoints = mission_ == MissionKind::Full || mission_ == MissionKind::Waypoints;
    bool lands_platform = mission_ == MissionKind::Full || mission_ == MissionKind::SonarLanding;
    bool lands_truck = mission_ == MissionKind::Full || mission_ == MissionKind::TargetFollowing;

    PhaseResult takeoff{"takeoff", true, airborne_seen_, first_time_, takeoff_time_, ""};
    if (!airborne_seen_) takeoff.detail = "never left the ground";
    r.phases.push_back(takeoff);
    double phase_start = takeoff_time_;

    if (flies_waypoints) {
        bool all = !config_.waypoints.empty() && next_waypoint_ == config_.waypoints.size();
        PhaseResult p{"waypoints", airborne_seen_, all, phase_start, NAN, ""};
        p.detail = std::to_string(next_waypoint_) + "/" + std::to_string(config_.waypoints.size()) + " in order";
        if (next_waypoint_ > 0) p.end_s = waypoint_times_[next_waypoint_ - 1];
        r.phases.push_back(p);
        phase_start = p.end_s;
    }
    if (mission_ == MissionKind::Hover) {
        bool ok = std::isfinite(hover_max_error_) && hover_max_error_ <= 0.2;
        PhaseResult p{"hover", hover_point_set_, ok, takeoff_time_ + config_.hover_settle_s, last_time_, ""};
        if (std::isfinite(hover_max_error_)) p.detail = fmt("max deviation %.3f m", hover_max_error_);
        r.phases.push_back(p);
    }
    if (lands_platform) {
        PhaseResult p{"sonar_landing", airborne_seen_ && (!flies_waypoints || next_waypoint_ == config_.waypoints.size()),
                      platform_landed_, phase_start, platform_land_time_, ""};
        if (platform_landed_) p.detail = fmt("%.3f m from the platform centre", platform_error_);
        r.phases.push_back(p);
        phase_start = leave_platform_time_;
    }
    if (lands_truck) {
        bool reached = mission_ == MissionKind::TargetFollowing ? airborne_seen_ : platform_landed_;
        PhaseResult p{"target_following", reached, truck_landed_, phase_start, truck_land_time_, ""};
        if (truck_landed_) p.detail = fmt("%.3f m from the cargo-bed centre", truck_offset_);
        r.phases.push_back(p);
    }

    r.waypoint_times_s.assign(waypoint_times_.begin(), waypoint_times_.begin() + static_cast<std::ptrdiff_t>(next_waypoint_));
    r.platform_touchdown_error_m = platform_error_;
    if (std::isfinite(region_arrival_time_) && std::isfinite(platform_contact_time_) &&
        platform_contact_time_ >= region_arrival_time_)
        r.platform_arrival_to_touchdown_s = platform_contact_time_ - region_arrival_time_;
    if (descent_estimate_seen_) {
        r.platform_estimate_north_m = descent_estimate_.x();
        r.platform_estimate_east_m = descent_estimate_.y();
        r.platform_estimate_sigma_m = descent_sigma_;
        r.platform_true_north_m = descent_truth_.x();
        r.platform_true_east_m = descent_truth_.y();
        r.platform_estimate_error_m = (descent_estimate_ - descent_truth_).norm();
    }
    r.truck_touchdown_offset_m = truck_offset_;
    r.tracking_rms_m = tracking_samples_ > 0 ? std::sqrt(tracking_sq_sum_ / static_cast<double>(tracking_samples_)) : NAN;
    r.tracking_rms_near_m = tracking_near_samples_ > 0
                              ? std::sqrt(tracking_near_sq_sum_ / static_cast<double>(tracking_near_samples_))
                              : NAN;
    r.hover_max_error_m = hover_max_error_;
    const bool touched_down = truck_landed_ && std::isfinite(descent_contact_time_);
    r.first_detection_to_touchdown_s = touched_down ? descent_contact_time_ - first_detection_time_ : NAN;
    r.touchdown_relative_speed_m_s = touched_down ? descent_contact_speed_ : NAN;
    r.final_descent_captures = touched_down ? descent_captures_ : -1;
    r.final_descent_in_view_fraction =
        touched_down && descent_captures_ > 0
            ? static_cast<double>(descent_in_view_) / static_cast<double>(descent_captures_)
            : NAN;
    r.aborted_descents = follower_aborts_;
    estimation_.fill(r);

    bool all_ok = true;
    for (const PhaseResult& p : r.phases) all_ok = all_ok && p.success;
    r.success = all_ok && !failed_;
    if (failed_) {
        r.failure_reason = failure_;
    } else if (!all_ok) {
        for (const PhaseResult& p : r.phases) {
            if (!p.success) {
                r.failure_reason = p.name + (timed_out ? " not completed within the time limit" : " not completed");
                if (!p.detail.empty()) r.failure_reason += " (" + p.detail + ")";
                break;
            }
        }
    }
    r.outcome = outcome_name(outcome_.outcome(r.success));
    r.outcome_reason = outcome_.reason(r.success, timed_out);
}

}  // namespace sitl
