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
