// The referee's outcome classes, each on a hand-made scene of truth.
#include "sim_host/sitl/outcome.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "sim_host/sitl/referee.hpp"

namespace {

// A scene fed every 10 ms: climb straight up to 10 m, then whatever the test does.
struct Scene {
    sitl::OutcomeJudge judge{sitl::OutcomeLimits{}};
    double t = 0;
    sitl::RefereeInput in;

    Scene() {
        in.armed = true;
        in.touching_ground = true;
        feed(0.5);
        in.touching_ground = false;
        in.velocity_ned = Eigen::Vector3d(0, 0, -2);
        while (in.position_ned.z() > -10) {
            in.position_ned.z() -= 0.02;
            feed(0.01);
        }
        in.velocity_ned.setZero();
    }
    void feed(double seconds) {
        for (double s = 0; s < seconds - 1e-9; s += 0.01) {
            t += 0.01;
            in.t_s = t;
            judge.observe(in);
        }
    }
    // Falls at a constant vertical speed to the ground; on the contact step the speed is what
    // the contact left of it.
    void descend_and_touch(double down_speed, double speed_after_contact) {
        in.velocity_ned = Eigen::Vector3d(0, 0, down_speed);
        while (in.position_ned.z() < 0) {
            in.position_ned.z() += down_speed * 0.01;
            feed(0.01);
        }
        in.position_ned.z() = 0;
        in.touching_ground = true;
        in.velocity_ned.z() = speed_after_contact;
        feed(0.01);
        in.velocity_ned.setZero();
    }
    sitl::Outcome outcome() const { return judge.outcome(false); }
};

TEST(Outcome, GentleLandingDisarmedIsSafe) {
    Scene s;
    s.descend_and_touch(0.5, 0.1);
    s.in.armed = false;
    s.feed(2.0);
    EXPECT_EQ(s.outcome(), sitl::Outcome::Safe);
    EXPECT_EQ(s.judge.outcome(true), sitl::Outcome::Success);  // the mission's own criterion first
}

// 5 m/s at the instant before contact is a crash even though the contact step reads 0.2 m/s;
// 2.5 m/s is not (limit 3 m/s).
TEST(Outcome, TouchdownFasterThanTheLimitIsACrash) {
    Scene hard;
    hard.descend_and_touch(5.0, 0.2);
    EXPECT_EQ(hard.outcome(), sitl::Outcome::Crash);
    EXPECT_NE(hard.judge.reason(false, false).find("5.00 m/s"), std::string::npos) << hard.judge.reason(false, false);
    EXPECT_EQ(hard.judge.outcome(true), sitl::Outcome::Crash);  // whatever the mission says
    Scene firm;
    firm.descend_and_touch(2.5, 0.2);
    firm.in.armed = false;
    firm.feed(2.0);
    EXPECT_EQ(firm.outcome(), sitl::Outcome::Safe);
}

TEST(Outcome, TiltedPastSixtyDegreesOnContactIsACrash) {
    for (double roll_deg : {50.0, 70.0}) {
        Scene s;
        s.descend_and_touch(0.5, 0.1);
        s.in.attitude_ned = Eigen::Quaterniond(Eigen::AngleAxisd(roll_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()));
        s.in.armed = false;
        s.feed(0.5);
        EXPECT_EQ(s.outcome(), roll_deg > 60 ? sitl::Outcome::Crash : sitl::Outcome::Safe) << roll_deg;
    }
}

TEST(Outcome, TouchingTheTrucksCabIsACrash) {
    Scene s;
    s.in.touching_truck_cab = true;
    s.feed(0.05);
    s.in.touching_truck_cab = false;
    s.feed(1.0);
    EXPECT_EQ(s.outcome(), sitl::Outcome::Crash);
    EXPECT_EQ(s.judge.reason(false, false), "hit the truck's cab");
}

// The geofence is 300 m from the start, horizontally: 299 m is inside, 301 m a flyaway even
// after coming back.
TEST(Outcome, OutsideTheGeofenceIsAFlyaway) {
    Scene inside;
    inside.in.position_ned.head<2>() = Eigen::Vector2d(299.0 * 0.6, 299.0 * 0.8);
    inside.feed(0.1);
    EXPECT_EQ(inside.outcome(), sitl::Outcome::Airborne);
    Scene out;
    out.in.position_ned.head<2>() = Eigen::Vector2d(301.0 * 0.6, 301.0 * 0.8);
    out.feed(0.1);
    out.in.position_ned.head<2>() = Eigen::Vector2d::Zero();
    out.feed(0.1);
    EXPECT_EQ(out.outcome(), sitl::Outcome::Flyaway);
    EXPECT_EQ(out.judge.outcome(true), sitl::Outcome::Flyaway);
}

TEST(Outcome, StillFlyingAtTheEndIsAirborneAndLandedArmedIsItsOwnClass) {
    Scene flying;
    flying.feed(1.0);
    EXPECT_EQ(flying.outcome(), sitl::Outcome::Airborne);
    EXPECT_EQ(flying.judge.reason(false, true), "still airborne at the time limit");
    Scene armed;
    armed.descend_and_touch(0.5, 0.1);
    armed.feed(2.0);  // still armed
    EXPECT_EQ(armed.outcome(), sitl::Outcome::LandedArmed);
}

// Through the referee: a sonar landing that ends on the ground (not the platform) has failed
// its mission, but ended safely; the result carries both.
TEST(Outcome, TheRefereesResultCarriesTheOutcome) {
    sitl::Referee ref(sitl::MissionKind::SonarLanding, sitl::RefereeConfig{});
    // Climb, land gently, disarm.
    sitl::RefereeInput in;
    double t = 0;
    auto feed = [&](double seconds) {
        for (double k = 0; k < seconds - 1e-9; k += 0.01) {
            t += 0.01;
            in.t_s = t;
            ref.observe(in);
        }
    };
    in.armed = true;
    in.touching_ground = true;
    feed(0.5);
    in.touching_ground = false;
    in.position_ned.z() = -5;
    feed(1.0);
    in.position_ned.z() = 0;
    in.touching_ground = true;
    in.armed = false;
    feed(2.0);
    sitl::RunResult r;
    ref.fill(r, false);
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.outcome, "safe");
    EXPECT_FALSE(r.outcome_reason.empty());
}

}  // namespace
