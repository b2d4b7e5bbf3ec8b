#include "sim_host/sitl/outcome.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "sim_host/sitl/referee.hpp"

namespace sitl {

namespace {
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
// At rest on a surface, as the referee counts a touchdown (RefereeConfig::settle_speed_m_s).
constexpr double kRestSpeed = 0.3;

std::string fmt(const char* f, double a, double b) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), f, a, b);
    return buf;
}
}  // namespace

const char* outcome_name(Outcome outcome) {
    switch (outcome) {
        case Outcome::Success: return "success";
        case Outcome::Safe: return "safe";
        case Outcome::Crash: return "crash";
        case Outcome::Flyaway: return "flyaway";
        case Outcome::Airborne: return "airborne";
        case Outcome::LandedArmed: return "landed_armed";
    }
    return "unknown";
}

void OutcomeJudge::observe(const RefereeInput& in) {
    if (!started_) {
        started_ = true;
        home_ = in.position_ned.head<2>();
    }
    const bool touching = in.touching_ground || in.touching_platform || in.touching_truck_bed || in.touching_truck_cab;
    if (!touching && in.position_ned.z() < -0.5) airborne_seen_ = true;
    // The surface moves with the truck: speeds are taken relative to the bed when on it (the
    // truck drives on level ground, so this is the vehicle's own vertical speed elsewhere).
    const double surface_down = in.touching_truck_bed || in.touching_truck_cab ? in.truck_velocity_ned.z() : 0.0;
    const double down_speed = in.velocity_ned.z() - surface_down;

    if (!crashed_ && airborne_seen_ && touching) {
        if (in.touching_truck_cab) {
            crashed_ = true;
            why_ = "hit the truck's cab";
        } else if (!was_touching_) {
            // The step that made contact has already been slowed by it: the speed of the instant
            // before counts too.
            const double impact = std::max(previous_down_speed_, down_speed);
            if (impact > limits_.crash_vertical_speed_m_s) {
                crashed_ = true;
                why_ = fmt("touched down at %.2f m/s vertical (limit %.1f m/s)", impact, limits_.crash_vertical_speed_m_s);
            }
        }
        // Body z (down) against NED down: R(2, 2) is the cosine of the tilt.
        const double tilt_deg = std::acos(std::clamp(in.attitude_ned.toRotationMatrix()(2, 2), -1.0, 1.0)) * kRadToDeg;
        if (!crashed_ && tilt_deg > limits_.crash_tilt_deg) {
            crashed_ = true;
            why_ = fmt("tilted %.0f deg on contact (limit %.0f deg)", tilt_deg, limits_.crash_tilt_deg);
        }
    }
    const double from_home = (in.position_ned.head<2>() - home_).norm();
    if (!crashed_ && !flew_away_ && from_home > limits_.geofence_radius_m) {
        flew_away_ = true;
        why_ = fmt("%.1f m from the start, outside the %.1f m geofence", from_home, limits_.geofence_radius_m);
    }
    was_touching_ = touching;
    previous_down_speed_ = down_speed;
    touching_ = touching;
    armed_ = in.armed;
    speed_ = (in.velocity_ned - (in.touching_truck_bed ? in.truck_velocity_ned : Eigen::Vector3d::Zero())).norm();
}

Outcome OutcomeJudge::outcome(bool mission_success) const {
    if (crashed_) return Outcome::Crash;
    if (flew_away_) return Outcome::Flyaway;
    if (mission_success) return Outcome::Success;
    if (!touching_) return Outcome::Airborne;
    if (!armed_ && speed_ < kRestSpeed) return Outcome::Safe;
    return Outcome::LandedArmed;
}

std::string OutcomeJudge::reason(bool mission_success, bool timed_out) const {
    switch (outcome(mission_success)) {
        case Outcome::Crash:
        case Outcome::Flyaway: return why_;
        case Outcome::Success: return "";
        case Outcome::Safe: return "on a surface, disarmed, at rest, inside the geofence";
        case Outcome::Airborne: return timed_out ? "still airborne at the time limit" : "airborne when the run ended";
        case Outcome::LandedArmed: return armed_ ? "on a surface, still armed" : "on a surface, still moving";
    }
    return "";
}

}  // namespace sitl
