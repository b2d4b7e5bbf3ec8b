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
    // Each passed when first within 2 m: in order, the last 2 m (0.4 s at 5 m/s, 10 ms steps)
    // before the end of the line flown to it.
    ASSERT_EQ(r.waypoint_times_s.size(), 3u);
    EXPECT_LT(r.waypoint_times_s[0], r.waypoint_times_s[1]);
    EXPECT_LT(r.waypoint_times_s[1], r.waypoint_times_s[2]);
    EXPECT_NEAR(r.waypoint_times_s[2], f.t - 0.4, 0.011);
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
    EXPECT_EQ(r.waypoint_times_s.size(), 1u);  // only the first counts, when flown last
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

// Arrival is the first instant over the search region (SL_AREA_*), touchdown the first contact
// with the platform; the estimate reported is the one of the first instant the firmware said it
// descends, beside the truth of that instant.
TEST(Referee, PlatformArrivalToTouchdownAndTheEstimateAtDescent) {
    sitl::RefereeConfig c;
    c.search_region_centre = Eigen::Vector2d(0, 100);
    c.search_region_size_m = 3;
    sitl::Referee ref(sitl::MissionKind::SonarLanding, c);
    Flight f{ref};
    const Eigen::Vector3d centre(0.5, 100.2, -1.1);
    f.fly_to({0, 0, -5});
    f.fly_to({0, 98.0, -5});   // 0.5 m short of the region's border (98.5): not there yet
    f.fly_to({0, 98.55, -5});  // over it at the last step of this leg
    const double arrival = f.t;
    sitl::RefereeInput in;
    in.t_s = f.t += 10.0;
    in.position_ned = Eigen::Vector3d(0.5, 100.2, -5);
    in.armed = true;
    in.platform_centre_ned = centre;
    in.sonar_descending = true;
    in.sonar_centre_estimate = Eigen::Vector2d(0.53, 100.16);
    in.sonar_centre_sigma_m = 0.02;
    ref.observe(in);
    in.t_s = f.t += 0.01;
    in.sonar_centre_estimate = Eigen::Vector2d(9, 9);  // later reports do not count
    ref.observe(in);
    f.p = Eigen::Vector3d(0.5, 100.2, -1.1);
    f.rest(2.0, true, centre);
    sitl::RunResult r;
    ref.fill(r, false);
    ASSERT_TRUE(r.success) << r.failure_reason;
    EXPECT_NEAR(r.platform_arrival_to_touchdown_s, (f.t - 2.0 + 0.01) - arrival, 0.011);
    EXPECT_DOUBLE_EQ(r.platform_estimate_north_m, 0.53);
    EXPECT_DOUBLE_EQ(r.platform_estimate_east_m, 100.16);
    EXPECT_DOUBLE_EQ(r.platform_estimate_sigma_m, 0.02);
    EXPECT_DOUBLE_EQ(r.platform_true_north_m, 0.5);
    EXPECT_DOUBLE_EQ(r.platform_true_east_m, 100.2);
    EXPECT_NEAR(r.platform_estimate_error_m, 0.05, 1e-9);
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

namespace {

// A landing on a truck driving north at 4 m/s on a straight road, fed every 10 ms (tick k at
// t = k/100): on the ground until 0.5 s (a detection at 0.1 s, before the phase started, does not
// count); 20 m behind the truck at 8 m up until 2 s (first detection at 1.0 s); over the bed at
// 5 m above it until 3 s (a descent that is then abandoned); back at 7 m (above the 6 m follow
// height less its margin) until 4 s; then down at 1 m/s from 5 m to the bed, touching it at 9 s
// at (4.3, 0, 0.4) m/s, and resting on it, disarmed. Captures at every x.25 and x.75 s; the bed
// is out of the image at those of the abandoned descent and at 6.25 and 6.75 s.
struct TruckLanding {
    static constexpr double kSpeed = 4.0;
    static constexpr int kLast = 1100;
    static double t(int k) { return k * 0.01; }

    static sitl::RefereeInput at(int k) {
        const double tk = t(k);
        sitl::RefereeInput in;
        in.t_s = tk;
        in.truck_position_ned = {kSpeed * tk, 0, 0};
        in.truck_bed_centre_ned = {kSpeed * tk, 0, -1};
        in.truck_velocity_ned = {kSpeed, 0, 0};
        in.armed = k < 900;
        const Eigen::Vector3d bed = in.truck_bed_centre_ned;
        if (k < 50) {
            in.position_ned = {0, 0, 0};
            in.touching_ground = true;
        } else if (k < 200) {
            in.position_ned = bed + Eigen::Vector3d(-20, 0, -7);
            in.velocity_ned = in.truck_velocity_ned;
        } else if (k < 300) {
            in.position_ned = bed + Eigen::Vector3d(0, 0, -5);
            in.velocity_ned = in.truck_velocity_ned;
        } else if (k < 400) {
            in.position_ned = bed + Eigen::Vector3d(0, 0, -7);
            in.velocity_ned = in.truck_velocity_ned;
        } else if (k < 900) {
            in.position_ned = bed + Eigen::Vector3d(0, 0, -5 + (tk - 4.0));
            in.velocity_ned = {kSpeed, 0, 1.0};
        } else {
            in.position_ned = bed;
            in.velocity_ned = k == 900 ? Eigen::Vector3d(4.3, 0, 0.4) : in.truck_velocity_ned;
            in.touching_truck_bed = true;
        }
        in.camera_detection = k == 10 || k == 100 || (k > 100 && k % 50 == 25);
        in.camera_capture = k % 50 == 25;
        in.truck_in_view = in.camera_capture && !(k >= 200 && k < 300) && k != 625 && k != 675;
        // The track: invalid on the ground, 3 m off while far, 0.4 m off within 10 m.
        in.tracker_valid = k >= 50;
        in.tracker_position_ned = in.truck_position_ned + (k < 200 ? Eigen::Vector3d(0, 3, 0) : Eigen::Vector3d(0, 0, 0.4));
        in.follower_aborts = k < 300 ? 0 : 1;
        return in;
    }
};

// The landing flown through the referee, each sample first changed by alter(k, in).
template <class Alter>
void fly_landing(sitl::Referee& ref, Alter alter) {
    for (int k = 0; k <= TruckLanding::kLast; ++k) {
        sitl::RefereeInput in = TruckLanding::at(k);
        alter(k, in);
        ref.observe(in);
    }
}

// From 9 s the vehicle rests on the ground 5 m beside the road instead of on the bed.
void end_beside_the_road(int k, sitl::RefereeInput& in) {
    if (k < 900) return;
    in.position_ned = {in.truck_bed_centre_ned.x(), 5, 0};
    in.velocity_ned.setZero();
    in.touching_truck_bed = false;
    in.touching_ground = true;
}

}  // namespace

TEST(Referee, TruckLandingFigures) {
    sitl::Referee ref(sitl::MissionKind::TargetFollowing, {});
    fly_landing(ref, [](int, sitl::RefereeInput&) {});
    sitl::RunResult r;
    ref.fill(r, false);
    ASSERT_TRUE(r.success) << r.failure_reason;
    // Touchdown at 9.0 s, first detection of the phase at 1.0 s.
    EXPECT_NEAR(r.first_detection_to_touchdown_s, 8.0, 1e-9);
    // |(4.3, 0, 0.4) - (4, 0, 0)| = |(0.3, 0, 0.4)| = 0.5.
    EXPECT_NEAR(r.touchdown_relative_speed_m_s, 0.5, 1e-12);
    // The final descent starts at 4 s: captures at 4.25, 4.75, ..., 8.75 s (ten), two out of view.
    EXPECT_EQ(r.final_descent_captures, 10);
    EXPECT_NEAR(r.final_descent_in_view_fraction, 0.8, 1e-12);
    EXPECT_EQ(r.aborted_descents, 1);
    // Near (from 2 s on, ticks 200..899; from 9 s it stands on the bed, where the camera is
    // blind and nothing is scored): 0.4 m throughout; all: 150 far ticks at 3 m besides.
    EXPECT_NEAR(r.tracking_rms_near_m, 0.4, 1e-12);
    EXPECT_NEAR(r.tracking_rms_m, std::sqrt((150 * 9.0 + 700 * 0.16) / 850.0), 1e-12);
    EXPECT_NEAR(r.truck_touchdown_offset_m, 0.0, 1e-9);
}

// reads_truck() covers every instant observe() reads the truck at: the same flights with the
// truck's fields poisoned (NaN) whenever it says they are not read give the very same figures, for
// the following mission and for the full one (no platform landing in it: the truck is read only
// with a valid track, here none, or on the bed), on the bed or beside the road at the end.
TEST(Referee, ReadsTruckCoversEveryUseOfTheTruck) {
    const double nan = std::nan("");
    for (sitl::MissionKind mission : {sitl::MissionKind::TargetFollowing, sitl::MissionKind::Full}) {
        for (bool beside_the_road : {false, true}) {
            auto alter = [&](int k, sitl::RefereeInput& in) {
                if (mission == sitl::MissionKind::Full) in.tracker_valid = false;
                if (beside_the_road) end_beside_the_road(k, in);
            };
            sitl::Referee all(mission, {});
            sitl::Referee asked(mission, {});
            int unread = 0;
            for (int k = 0; k <= TruckLanding::kLast; ++k) {
                sitl::RefereeInput in = TruckLanding::at(k);
                alter(k, in);
                all.observe(in);
                if (!asked.reads_truck(in)) {
                    in.truck_bed_centre_ned.setConstant(nan);
                    in.truck_position_ned.setConstant(nan);
                    in.truck_velocity_ned.setConstant(nan);
                    in.truck_yaw_rad = nan;
                    ++unread;
                }
                asked.observe(in);
            }
            sitl::RunResult a, b;
            all.fill(a, false);
            asked.fill(b, false);
            EXPECT_EQ(sitl::format_json(a), sitl::format_json(b));
            // On the ground before takeoff at least (the full mission: all but the bed's ticks).
            EXPECT_GE(unread, mission == sitl::MissionKind::Full ? 800 : 50);
        }
    }
}

TEST(Referee, TruckFiguresAreNullWithoutATouchdownOnTheBed) {
    sitl::Referee ref(sitl::MissionKind::TargetFollowing, {});
    // The same flight, but it ends on the ground beside the road instead of on the bed.
    fly_landing(ref, [](int k, sitl::RefereeInput& in) {
        in.follower_aborts = -1;  // a firmware that does not say
        end_beside_the_road(k, in);
    });
    sitl::RunResult r;
    ref.fill(r, false);
    EXPECT_FALSE(r.success);
    EXPECT_TRUE(std::isnan(r.first_detection_to_touchdown_s));
    EXPECT_TRUE(std::isnan(r.touchdown_relative_speed_m_s));
    EXPECT_TRUE(std::isnan(r.final_descent_in_view_fraction));
    EXPECT_EQ(r.final_descent_captures, -1);
    EXPECT_EQ(r.aborted_descents, -1);
    EXPECT_NEAR(r.tracking_rms_near_m, 0.4, 1e-12);
}

TEST(RunResult, TruckFiguresInTheJsonLine) {
    sitl::RunResult r;
    r.mission = sitl::MissionKind::TargetFollowing;
    std::string j = sitl::format_json(r);
    for (const char* key : {"tracking_rms_near_m", "first_detection_to_touchdown_s", "touchdown_relative_speed_m_s",
                            "final_descent_in_view_fraction", "final_descent_captures", "aborted_descents"}) {
        EXPECT_NE(j.find(std::string("\"") + key + "\":null"), std::string::npos) << key;
    }
    EXPECT_NE(j.find("\"waypoint_times_s\":[]"), std::string::npos) << j;
    r.waypoint_times_s = {12.5, 30.25};
    EXPECT_NE(sitl::format_json(r).find("\"waypoint_times_s\":[12.500,30.250]"), std::string::npos);
    r.first_detection_to_touchdown_s = 31.25;
    r.aborted_descents = 2;
    r.final_descent_in_view_fraction = 0.75;
    r.final_descent_captures = 8;
    j = sitl::format_json(r);
    EXPECT_NE(j.find("\"first_detection_to_touchdown_s\":31.250"), std::string::npos) << j;
    EXPECT_NE(j.find("\"aborted_descents\":2"), std::string::npos) << j;
    EXPECT_NE(j.find("\"final_descent_in_view_fraction\":0.7500,\"final_descent_captures\":8"), std::string::npos) << j;
    const std::string s = sitl::format_summary(r);
    EXPECT_NE(s.find("first detection to touchdown 31.250 s"), std::string::npos) << s;
    EXPECT_NE(s.find("75.0 % of 8 captures"), std::string::npos) << s;
    EXPECT_NE(s.find("aborted descents 2"), std::string::npos) << s;
}

TEST(RunResult, BatchTableCarriesTheTruckFigures) {
    sitl::RunResult r;
    r.seed = 7;
    r.mission = sitl::MissionKind::TargetFollowing;
    r.tracking_rms_near_m = 0.25;
    r.first_detection_to_touchdown_s = 31.25;
    r.final_descent_in_view_fraction = 0.95;
    r.aborted_descents = 1;
    const std::string t = sitl::format_batch_table({r});
    EXPECT_NE(t.find("rms_near  detect_s  in_view aborts"), std::string::npos) << t;
    EXPECT_NE(t.find("     0.250      31.2    0.950      1"), std::string::npos) << t;
}

// The same landing with the vehicle coming to rest (0.3, -0.4) m off the bed's centre: the offset
// is the horizontal distance from the bed's top centre, 0.5 m, whatever the height.
TEST(Referee, TruckBedOffsetAtAKnownPosition) {
    sitl::Referee ref(sitl::MissionKind::TargetFollowing, {});
    fly_landing(ref, [](int k, sitl::RefereeInput& in) {
        if (k >= 900) in.position_ned = in.truck_bed_centre_ned + Eigen::Vector3d(0.3, -0.4, -0.1);
    });
    sitl::RunResult r;
    ref.fill(r, false);
    ASSERT_TRUE(r.success) << r.failure_reason;
    EXPECT_NEAR(r.truck_touchdown_offset_m, 0.5, 1e-9);
    EXPECT_EQ(r.phases.back().detail, "0.500 m from the cargo-bed centre");
}

namespace {
// The truck landing, but from 9 s on the vehicle stands on the cab instead of the bed, the truck
// driving at `speed` (the cab moves with it).
sitl::RunResult cab_rest(double speed) {
    sitl::Referee ref(sitl::MissionKind::TargetFollowing, {});
    fly_landing(ref, [speed](int k, sitl::RefereeInput& in) {
        if (k < 900) return;
        in.touching_truck_bed = false;
        in.touching_truck_cab = true;
        in.velocity_ned = Eigen::Vector3d(speed, 0, 0);
        in.position_ned = in.truck_bed_centre_ned + Eigen::Vector3d(2.0, 0, -1.0);  // the cab, ahead
    });
    sitl::RunResult r;
    ref.fill(r, false);
    return r;
}
}  // namespace

// A rest on the truck's cab is not a landing on the bed: the phase is not won, no offset is
// scored; standing still on it (a stopped truck) is a failure that names the cab.
TEST(Referee, RestOnTheCabIsNotALanding) {
    const sitl::RunResult moving = cab_rest(TruckLanding::kSpeed);
    EXPECT_FALSE(moving.success);
    EXPECT_FALSE(moving.phases.back().success);
    EXPECT_TRUE(std::isnan(moving.truck_touchdown_offset_m));
    const sitl::RunResult stopped = cab_rest(0.0);
    EXPECT_FALSE(stopped.success);
    EXPECT_TRUE(std::isnan(stopped.truck_touchdown_offset_m));
    EXPECT_NE(stopped.failure_reason.find("cab"), std::string::npos) << stopped.failure_reason;
}

// A touchdown on the ground beside the truck (5 m to its side) fails the mission, by name and
// place: at rest from 9 s, judged landed a second later, beside the truck then at 4 m/s x 10 s.
TEST(Referee, TouchdownOnTheGroundBesideTheTruckFails) {
    sitl::Referee ref(sitl::MissionKind::TargetFollowing, {});
    fly_landing(ref, end_beside_the_road);
    EXPECT_TRUE(ref.failed());
    sitl::RunResult r;
    ref.fill(r, false);
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.failure_reason.find("landed on the ground at (40.0, 5.0)"), std::string::npos) << r.failure_reason;
    EXPECT_TRUE(std::isnan(r.truck_touchdown_offset_m));
}

namespace {
// A hover mission: climbs to 3 m within a second, then holds; from 8 s after the take-off (the
// settling the referee ignores) it sways `sway` m north and back, for 10 s.
sitl::RunResult hover_with_sway(double sway) {
    sitl::Referee ref(sitl::MissionKind::Hover, {});
    for (int k = 0; k <= 2000; ++k) {
        const double t = k * 0.01;
        sitl::RefereeInput in;
        in.t_s = t;
        in.armed = true;
        in.touching_ground = k == 0;
        const double north = t < 10.0 ? 0.0 : sway * 0.5 * (1 - std::cos(t - 10.0));  // 0 .. sway
        in.position_ned = {north, 0, -std::min(3.0, 3.0 * t)};
        ref.observe(in);
    }
    sitl::RunResult r;
    ref.fill(r, true);
    return r;
}
}  // namespace

// The hover holds within 0.2 m once settled: 0.15 m passes, 0.3 m fails, the deviation reported.
TEST(Referee, HoverBeyondToleranceFails) {
    const sitl::RunResult good = hover_with_sway(0.15);
    EXPECT_TRUE(good.success) << good.failure_reason;
    EXPECT_NEAR(good.hover_max_error_m, 0.15, 1e-6);
    const sitl::RunResult bad = hover_with_sway(0.3);
    EXPECT_FALSE(bad.success);
    EXPECT_NEAR(bad.hover_max_error_m, 0.3, 1e-6);
    EXPECT_NE(bad.failure_reason.find("max deviation 0.300 m"), std::string::npos) << bad.failure_reason;
}
