#include "firmware/modules/failsafe/condition_monitor.hpp"

namespace failsafe {
namespace {

// Older than the timeout, or never seen.
bool stale(float age_s, float timeout_s) { return age_s < 0.f || age_s > timeout_s; }

}  // namespace

void ConditionMonitor::evaluate(const Inputs& in, bool (&raised)[FailsafePolicy::kCount]) const {
    using C = msg::FailsafeCondition;
    using P = msg::MissionPhase;
    const auto set = [&raised](C c, bool v) { raised[static_cast<int>(c)] = v; };
    // Touching down, the contact's jolt may make the estimator reject a fix for a few seconds
    // (seen on the truck's bed with CAN frames lost): the vehicle is landing already.
    set(C::Navigation, !in.touching_down && (stale(in.fix_age_s, config_.fix_timeout_s) || !in.estimator_healthy));
    // The sonar and the target matter only to the phases that use them; out of range (no echo)
    // still arrives as a reading: silence, or a reading frozen to the bit, is a lost sonar.
    set(C::Sonar, in.phase == P::SonarLanding && (stale(in.sonar_age_s, config_.sonar_timeout_s) || in.sonar_stuck));
    set(C::Target, in.phase == P::TargetFollowing && in.target_seen_this_phase &&
                       stale(in.target_age_s, config_.target_timeout_s));
    set(C::Gimbal, in.phase == P::TargetFollowing && in.gimbal_reported && !in.gimbal_online);
    set(C::CanNode, in.can_nodes_lost > 0);
    set(C::Geofence, in.home_set && (in.distance_from_home_m > config_.fence_radius_m ||
                                     in.height_above_home_m > config_.fence_height_m));
    set(C::Attitude, in.airborne && in.attitude_setpoint_fresh && in.tilt_error_rad > config_.tilt_error_rad);
    // A monitor that gives no full energy says nothing of the charge: neither condition. Its
    // silence is the CAN node's condition.
    const bool charge_known = in.battery_reported && in.battery_remaining >= 0.f;
    set(C::BatteryLow, charge_known && in.battery_remaining < config_.battery_low);
    set(C::BatteryCritical, charge_known && in.battery_remaining < config_.battery_critical);
    // A mission that gave up leaves the vehicle holding where it was: nobody is coming for it.
    set(C::Mission, in.airborne && in.mission_gave_up);
}

}  // namespace failsafe
