#include <gtest/gtest.h>

#include "firmware/modules/following/follower_logic.hpp"

using following::FollowerLogic;
using State = FollowerLogic::State;

namespace {

// A truck driving east at 2 m/s with a bed 1.2 m high; the vehicle follows the setpoint with a P
// controller plus the feed-forward (a point mass), the tracker's estimate is the truth with a
// small variance while "visible", the sonar sees the bed when the vehicle is over the truck.
struct Scene {
    Eigen::Vector3f truck = Eigen::Vector3f(0.f, -50.f, -1.2f);
    Eigen::Vector3f truck_v = Eigen::Vector3f(0.f, 2.f, 0.f);
    Eigen::Vector3f p = Eigen::Vector3f(10.f, -40.f, -12.f);
    uint64_t now = 1000000;
    uint64_t last_fix = 0;
    bool camera = true;
    bool truck_under_sonar_possible = true;
    bool contact_reads_ground = false;  // in contact the sonar reads about the height above ground
    bool landed = false, armed = true;

    FollowerLogic::Inputs inputs() const {
        FollowerLogic::Inputs in;
        in.now_us = now;
        in.position = p;
        in.target.position = truck;
        in.target.velocity = truck_v;
        in.target.var_position = Eigen::Vector3f::Constant(0.3f);
        in.target.last_correction_us = last_fix;
        in.target.initialised = last_fix != 0;
        const bool over = (p.head<2>() - truck.head<2>()).norm() < 1.0f && truck_under_sonar_possible;
        in.sonar_distance_m = over ? -p.z() - 1.2f : -p.z();
        in.sonar_valid = in.sonar_distance_m > 0.12f && in.sonar_distance_m < 4.9f;
        if (contact_reads_ground && over && -p.z() - 1.2f < 0.3f) {
            in.sonar_distance_m = -p.z() - 0.2f;
            in.sonar_valid = true;
        }
        in.landed = landed;
        in.armed = armed;
        return in;
    }

    void step(const FollowerLogic::Outputs& out, float dt) {
        now += static_cast<uint64_t>(dt * 1e6f);
        truck += truck_v * dt;
        if (camera && now - last_fix >= 500000) last_fix = now;  // 2 Hz detections
        Eigen::Vector3f v = 1.2f * (out.setpoint - p) + out.velocity_ff;
        if (v.norm() > 8.f) v *= 8.f / v.norm();
        p += v * dt;
        // Contact with the bed: moves with the truck.
        if ((p.head<2>() - truck.head<2>()).norm() < 1.0f && p.z() > truck.z()) {
            p.z() = truck.z();
            landed = true;
        }
        if (out.request_disarm) armed = false;
    }
};

}  // namespace

TEST(Follower, SearchApproachFollowDescendLandDone) {
    FollowerLogic f;
    f.configure(FollowerLogic::Config{});
    Scene s;
    s.camera = false;
    f.start(s.now);
    bool seen[7] = {};
    FollowerLogic::Outputs out;
    for (int k = 0; k < 50 * 5; ++k) {  // 5 s without a track: searching with the gimbal sweeping
        out = f.update(s.inputs());
        s.step(out, 0.02f);
    }
    EXPECT_EQ(f.state(), State::Search);
    EXPECT_FALSE(out.gimbal_automatic);
    EXPECT_NEAR(s.p.z(), -12.f, 0.2f);
    s.camera = true;
    for (int k = 0; k < 50 * 120 && f.state() != State::Done; ++k) {
        out = f.update(s.inputs());
        seen[static_cast<int>(f.state())] = true;
        s.step(out, 0.02f);
    }
    EXPECT_EQ(f.state(), State::Done);
    for (State st : {State::Approach, State::Follow, State::Descend, State::Land}) EXPECT_TRUE(seen[static_cast<int>(st)]);
    EXPECT_FALSE(seen[static_cast<int>(State::Abort)]);
    EXPECT_LT((s.p.head<2>() - s.truck.head<2>()).norm(), 1.0f);
    EXPECT_FALSE(s.armed);
}

// In the last metres the sonar sees the ground instead of the bed (the estimate is wrong): abort,
// climb back to the follow height, then try again once the sonar agrees.
TEST(Follower, AbortsWhenSonarSeesNoTruckBelow) {
    FollowerLogic f;
    f.configure(FollowerLogic::Config{});
    Scene s;
    s.truck_under_sonar_possible = false;
    f.start(s.now);
    bool aborted = false;
    float highest_after_abort = 0.f;
    FollowerLogic::Outputs out;
    for (int k = 0; k < 50 * 90; ++k) {
        out = f.update(s.inputs());
        if (f.state() == State::Abort) aborted = true;
        if (aborted) highest_after_abort = std::fmax(highest_after_abort, -s.p.z());
        s.step(out, 0.02f);
        if (s.landed) break;
    }
    EXPECT_TRUE(aborted);
    EXPECT_GE(f.aborts(), 1u);
    EXPECT_FALSE(s.landed);
    EXPECT_GT(highest_after_abort, 1.2f + 4.f);  // climbed back near the follow height
}

// A track that goes stale while following sends the follower back to search.
TEST(Follower, StaleTrackReturnsToSearch) {
    FollowerLogic f;
    f.configure(FollowerLogic::Config{});
    Scene s;
    f.start(s.now);
    FollowerLogic::Outputs out;
    for (int k = 0; k < 50 * 8 && f.state() != State::Follow; ++k) {
        out = f.update(s.inputs());
        s.step(out, 0.02f);
    }
    ASSERT_EQ(f.state(), State::Follow);
    s.camera = false;
    for (int k = 0; k < 50 * 4; ++k) {
        out = f.update(s.inputs());
        s.step(out, 0.02f);
    }
    EXPECT_EQ(f.state(), State::Search);
}

// A track whose variance is above the gate is not followed.
TEST(Follower, VarianceGate) {
    FollowerLogic f;
    f.configure(FollowerLogic::Config{});
    Scene s;
    f.start(s.now);
    s.last_fix = s.now;
    FollowerLogic::Inputs in = s.inputs();
    in.target.var_position = Eigen::Vector3f::Constant(20.f);
    f.update(in);
    EXPECT_EQ(f.state(), State::Search);
    in.target.var_position = Eigen::Vector3f::Constant(0.5f);
    f.update(in);
    EXPECT_EQ(f.state(), State::Approach);
}

// In contact with the bed the SITL sonar read nonsense that looked like the ground (0.7 m on a
// 1 m bed); below the commit height the landing goes on regardless.
TEST(Follower, LandingCommittedLowOverTheBed) {
    FollowerLogic f;
    f.configure(FollowerLogic::Config{});
    Scene s;
    s.contact_reads_ground = true;
    f.start(s.now);
    bool aborted = false;
    FollowerLogic::Outputs out;
    for (int k = 0; k < 50 * 120 && f.state() != State::Done; ++k) {
        out = f.update(s.inputs());
        aborted = aborted || f.state() == State::Abort;
        s.step(out, 0.02f);
    }
    EXPECT_FALSE(aborted);
    EXPECT_EQ(f.state(), State::Done);
    EXPECT_FALSE(s.armed);
    // Without the commit the same scene aborts: a commit height of zero never commits.
    FollowerLogic::Config no_commit;
    no_commit.commit_height_m = 0.f;
    FollowerLogic g;
    g.configure(no_commit);
    Scene t;
    t.contact_reads_ground = true;
    g.start(t.now);
    for (int k = 0; k < 50 * 120 && g.aborts() == 0; ++k) {
        out = g.update(t.inputs());
        t.step(out, 0.02f);
    }
    EXPECT_GE(g.aborts(), 1u);
}

// The feed-forward follows the tracker's velocity smoothly (first order, smooth_velocity_s) and
// never beyond the truck's plausible speed.
TEST(Follower, FeedForwardSmoothedAndClamped) {
    FollowerLogic::Config c;
    FollowerLogic f;
    f.configure(c);
    Scene s;
    s.last_fix = s.now;
    f.start(s.now);
    FollowerLogic::Inputs in = s.inputs();
    FollowerLogic::Outputs out = f.update(in);  // search -> approach, reference starts at the track
    ASSERT_EQ(f.state(), State::Approach);
    in.now_us += 20000;
    in.target.last_correction_us = in.now_us;
    out = f.update(in);
    EXPECT_NEAR(out.velocity_ff.y(), 2.f, 1e-5f);
    // The estimate jumps to 10 m/s east: clamped to 3.5 m/s, approached with time constant 1.5 s.
    in.target.velocity = Eigen::Vector3f(0.f, 10.f, 0.f);
    float expected = 2.f;
    for (int k = 0; k < 50; ++k) {
        in.now_us += 20000;
        in.target.last_correction_us = in.now_us;
        out = f.update(in);
        expected += (0.02f / c.smooth_velocity_s) * (c.target_speed_max_m_s - expected);
    }
    EXPECT_NEAR(out.velocity_ff.y(), expected, 1e-3f);
    EXPECT_LT(out.velocity_ff.y(), c.target_speed_max_m_s);
    EXPECT_GT(out.velocity_ff.y(), 2.f + 0.4f * (c.target_speed_max_m_s - 2.f));  // 1 s of 1.5 s: ~49 %
}
