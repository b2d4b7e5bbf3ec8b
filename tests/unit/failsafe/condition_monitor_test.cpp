#include <gtest/gtest.h>

#include "firmware/modules/failsafe/condition_monitor.hpp"

using failsafe::ConditionMonitor;
using msg::FailsafeCondition;
using msg::MissionPhase;

namespace {

// A healthy vehicle in the air, in the given phase.
ConditionMonitor::Inputs healthy(MissionPhase phase) {
    ConditionMonitor::Inputs in;
    in.phase = phase;
    in.airborne = true;
    in.fix_age_s = 0.1f;
    in.estimator_healthy = true;
    in.sonar_age_s = 0.05f;
    in.target_seen_this_phase = true;
    in.target_age_s = 0.5f;
    in.gimbal_reported = true;
    in.gimbal_online = true;
    in.home_set = true;
    in.distance_from_home_m = 50.f;
    in.height_above_home_m = 10.f;
    in.attitude_setpoint_fresh = true;
    in.tilt_error_rad = 0.05f;
    in.battery_reported = true;
    in.battery_remaining = 0.8f;
    return in;
}

bool raised(const ConditionMonitor& m, const ConditionMonitor::Inputs& in, FailsafeCondition c) {
    bool r[failsafe::FailsafePolicy::kCount] = {};
    m.evaluate(in, r);
    return r[static_cast<int>(c)];
}

int raised_count(const ConditionMonitor& m, const ConditionMonitor::Inputs& in) {
    bool r[failsafe::FailsafePolicy::kCount] = {};
    m.evaluate(in, r);
    int n = 0;
    for (bool b : r) n += b ? 1 : 0;
    return n;
}

}  // namespace

TEST(ConditionMonitor, AHealthyVehicleRaisesNothingInAnyPhase) {
    ConditionMonitor m;
    for (MissionPhase p : {MissionPhase::Waypoints, MissionPhase::SonarLanding, MissionPhase::TargetFollowing}) {
        EXPECT_EQ(raised_count(m, healthy(p)), 0) << msg::phase_name(p);
    }
}

TEST(ConditionMonitor, NavigationIsAStaleOrMissingFixOrAnUnhealthyEstimator) {
    ConditionMonitor::Config c;
    c.fix_timeout_s = 1.f;
    ConditionMonitor m;
    m.configure(c);
    ConditionMonitor::Inputs in = healthy(MissionPhase::Waypoints);
    in.fix_age_s = 0.99f;
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Navigation));
    in.fix_age_s = 1.01f;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::Navigation));
    in.fix_age_s = -1.f;  // never had one
    EXPECT_TRUE(raised(m, in, FailsafeCondition::Navigation));
    in = healthy(MissionPhase::Waypoints);
    in.estimator_healthy = false;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::Navigation));
    in.touching_down = true;  // the contact's jolt: landing already
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Navigation));
}

TEST(ConditionMonitor, ASilentSonarMattersOnlyDuringTheSonarLanding) {
    ConditionMonitor m;
    ConditionMonitor::Inputs in = healthy(MissionPhase::SonarLanding);
    in.sonar_age_s = 5.f;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::Sonar));
    in.phase = MissionPhase::Waypoints;
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Sonar));
}

TEST(ConditionMonitor, TheTargetIsLostOnlyOnceItWasSeenInThePhase) {
    ConditionMonitor::Config c;
    c.target_timeout_s = 30.f;
    ConditionMonitor m;
    m.configure(c);
    ConditionMonitor::Inputs in = healthy(MissionPhase::TargetFollowing);
    in.target_age_s = 31.f;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::Target));
    in.target_seen_this_phase = false;  // still searching: not lost
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Target));
    in = healthy(MissionPhase::TargetFollowing);
    in.target_age_s = 29.f;
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Target));
}

TEST(ConditionMonitor, AnOfflineGimbalMattersWhileFollowing) {
    ConditionMonitor m;
    ConditionMonitor::Inputs in = healthy(MissionPhase::TargetFollowing);
    in.gimbal_online = false;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::Gimbal));
    in.phase = MissionPhase::SonarLanding;
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Gimbal));
}

TEST(ConditionMonitor, GeofenceIsRadiusOrHeightAroundHome) {
    ConditionMonitor::Config c;
    c.fence_radius_m = 100.f;
    c.fence_height_m = 40.f;
    ConditionMonitor m;
    m.configure(c);
    ConditionMonitor::Inputs in = healthy(MissionPhase::Waypoints);
    in.distance_from_home_m = 100.5f;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::Geofence));
    in.distance_from_home_m = 99.5f;
    in.height_above_home_m = 40.5f;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::Geofence));
    in.height_above_home_m = 39.5f;
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Geofence));
    in.distance_from_home_m = 1000.f;
    in.home_set = false;  // no home, no fence
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Geofence));
}

TEST(ConditionMonitor, TiltErrorCountsInTheAirWithAFreshSetpoint) {
    ConditionMonitor::Config c;
    c.tilt_error_rad = 0.8f;
    ConditionMonitor m;
    m.configure(c);
    ConditionMonitor::Inputs in = healthy(MissionPhase::Waypoints);
    in.tilt_error_rad = 0.81f;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::Attitude));
    in.attitude_setpoint_fresh = false;
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Attitude));
    in.attitude_setpoint_fresh = true;
    in.airborne = false;
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Attitude));
}

TEST(ConditionMonitor, ALostCanNodeIsRaisedInEveryPhase) {
    ConditionMonitor m;
    ConditionMonitor::Inputs in = healthy(MissionPhase::Waypoints);
    in.can_nodes_lost = 1;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::CanNode));
    EXPECT_EQ(raised_count(m, in), 1);
}

// 25 % and 10 % by default: low at 0.24 (not critical), both at 0.09; a monitor that cannot say
// (no full energy: a negative share) and one never heard raise neither.
TEST(ConditionMonitor, BatteryLowAndCriticalByTheEnergyLeft) {
    ConditionMonitor m;
    ConditionMonitor::Inputs in = healthy(MissionPhase::Waypoints);
    in.battery_remaining = 0.26f;
    EXPECT_EQ(raised_count(m, in), 0);
    in.battery_remaining = 0.24f;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::BatteryLow));
    EXPECT_FALSE(raised(m, in, FailsafeCondition::BatteryCritical));
    in.battery_remaining = 0.09f;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::BatteryLow));
    EXPECT_TRUE(raised(m, in, FailsafeCondition::BatteryCritical));
    in.battery_remaining = -1.f;
    EXPECT_EQ(raised_count(m, in), 0);
    in.battery_remaining = 0.05f;
    in.battery_reported = false;
    EXPECT_EQ(raised_count(m, in), 0);
    ConditionMonitor::Config c;
    c.battery_low = 0.5f;
    c.battery_critical = 0.3f;
    m.configure(c);
    in.battery_reported = true;
    in.battery_remaining = 0.4f;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::BatteryLow));
    EXPECT_FALSE(raised(m, in, FailsafeCondition::BatteryCritical));
}

TEST(ConditionMonitor, AStuckSonarIsALostSonarDuringTheSonarLanding) {
    ConditionMonitor m;
    ConditionMonitor::Inputs in = healthy(MissionPhase::SonarLanding);
    in.sonar_stuck = true;  // readings arrive (age 0.05 s), all the same
    EXPECT_TRUE(raised(m, in, FailsafeCondition::Sonar));
    in.phase = MissionPhase::Waypoints;
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Sonar));
}

// A mission that gave up (the platform not found, say) in the air: the vehicle would hold there
// until its battery ran out. On the ground it is nothing.
TEST(ConditionMonitor, AMissionThatGaveUpInTheAirIsACondition) {
    ConditionMonitor m;
    ConditionMonitor::Inputs in = healthy(MissionPhase::Failed);
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Mission));
    in.mission_gave_up = true;
    EXPECT_TRUE(raised(m, in, FailsafeCondition::Mission));
    EXPECT_EQ(raised_count(m, in), 1);
    in.airborne = false;
    EXPECT_FALSE(raised(m, in, FailsafeCondition::Mission));
}
