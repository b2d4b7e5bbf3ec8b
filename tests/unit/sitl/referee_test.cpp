#include "sim_host/sitl/referee.hpp"

#include <gtest/gtest.h>

namespace {

sitl::RefereeConfig three_waypoints() {
    sitl::RefereeConfig c;
    c.waypoints = {{35, 60, -8}, {0, 80, -15}, {-35, 55, -13}};
    return c;
}

// Flies straight lines between points at 5 m/s, feeding the referee every 10 ms.
struct Flight {
    sitl::Referee& ref;
    double t = 0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    void fly_to(const Eigen::Vector3d& target, bool armed = true) {
        Eigen::Vector3d d = target - p;
        int steps = static_cast<int>(d.norm() / 0.05) + 1;
        Eigen::Vector3d v = d / (steps * 0.01);
        for (int k = 0; k < steps; ++k) {
            p += d / steps;
            t += 0.01;
            sitl::RefereeInput in;
            in.t_s = t;
            in.position_ned = p;
            in.velocity_ned = v;
            in.armed = armed;
            in.touching_ground = p.z() >= 0;
            ref.observe(in);
        }
    }
    void rest(double seconds, bool on_platform, const Eigen::Vector3d& platform = Eigen::Vector3d::Zero()) {
        for (double s = 0; s < seconds; s += 0.01) {
            t += 0.01;
            sitl::RefereeInput in;
            in.t_s = t;
            in.position_ned = p;
            in.touching_platform = on_platform;
            in.touching_ground = !on_platform;
            in.platform_centre_ned = platform;
            ref.observe(in);
        }
    }
};

}  // namespace

TEST(Referee, WaypointsInOrderFinishTheWaypointMission) {
    sitl::Referee ref(sitl::MissionKind::Waypoints, three_waypoints());
    Flight f{ref};
    f.fly_to({0, 0, -8});
    f.fly_to({35, 60, -8});
    f.fly_to({0, 80, -15});
    EXPECT_FALSE(ref.finished());
    f.fly_to({-35, 55, -13});
    EXPECT_TRUE(ref.finished());
    sitl::RunResult r;
    ref.fill(r, false);
    EXPECT_TRUE(r.success) << r.failure_reason;
    EXPECT_EQ(r.phases[1].detail, "3/3 in order");
}

TEST(Referee, OutOfOrderDoesNotCount) {
    sitl::Referee ref(sitl::MissionKind::Waypoints, three_waypoints());
    Flight f{ref};
    f.fly_to({0, 0, -8});
    f.fly_to({0, 80, -15});  // the second first
    f.fly_to({-35, 55, -13});
    EXPECT_EQ(ref.waypoints_passed(), 0u);
    f.fly_to({35, 60, -8});
    EXPECT_EQ(ref.waypoints_passed(), 1u);
    sitl::RunResult r;
    ref.fill(r, true);
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.failure_reason.find("waypoints not completed within the time limit"), std::string::npos);
}

TEST(Referee, PlatformTouchdownErrorIsHorizontalDistanceToCentre) {
    sitl::Referee ref(sitl::MissionKind::SonarLanding, {});
    Flight f{ref};
    Eigen::Vector3d centre(0.5, 100.2, -1.1);
    f.fly_to({0, 0, -5});
    f.fly_to({0.8, 100.6, -1.1});
    f.rest(0.5, true, centre);
    EXPECT_FALSE(ref.finished());  // not yet rested long enough
    f.rest(1.0, true, centre);
    EXPECT_TRUE(ref.finished());
    sitl::RunResult r;
    ref.fill(r, false);
    EXPECT_TRUE(r.success) << r.failure_reason;
    EXPECT_NEAR(r.platform_touchdown_error_m, 0.5, 1e-9);  // (0.3, 0.4) off
}

TEST(Referee, LandingOnTheGroundFailsTheSonarMission) {
    sitl::Referee ref(sitl::MissionKind::SonarLanding, {});
    Flight f{ref};
    f.fly_to({0, 0, -5});
    f.fly_to({0, 95, 0}, false);
    f.rest(2.0, false);
    EXPECT_TRUE(ref.failed());
    sitl::RunResult r;
    ref.fill(r, false);
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.failure_reason.find("landed on the ground"), std::string::npos);
}

TEST(Referee, TrackingRmsOverValidSamples) {
    sitl::Referee ref(sitl::MissionKind::TargetFollowing, {});
    const double errors[] = {3.0, 4.0, 0.0, 0.0};
    for (int k = 0; k < 4; ++k) {
        sitl::RefereeInput in;
        in.t_s = k;
        in.tracker_valid = k < 2;  // the last two are not scored
        in.truck_position_ned = {10, 0, 0};
        in.tracker_position_ned = {10 + errors[k], 0, 0};
        ref.observe(in);
    }
    sitl::RunResult r;
    ref.fill(r, false);
    EXPECT_NEAR(r.tracking_rms_m, std::sqrt((9.0 + 16.0) / 2), 1e-12);
}

TEST(Referee, NoWaypointsConfiguredIsNotASuccess) {
    sitl::Referee ref(sitl::MissionKind::Waypoints, {});
    Flight f{ref};
    f.fly_to({0, 0, -8});
    sitl::RunResult r;
    ref.fill(r, true);
    EXPECT_FALSE(r.success);
}

TEST(Referee, TakeoffNeedsHalfAMetre) {
    sitl::Referee ref(sitl::MissionKind::Hover, {});
    sitl::RefereeInput in;
    in.position_ned = {0, 0, -0.2};  // out of contact for a moment, but not flying
    ref.observe(in);
    sitl::RunResult r;
    ref.fill(r, true);
    EXPECT_FALSE(r.phases[0].success);
}
