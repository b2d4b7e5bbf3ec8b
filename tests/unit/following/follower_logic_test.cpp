#include <gtest/gtest.h>

#include <cmath>

#include "firmware/modules/following/follower_logic.hpp"

using following::DescentGate;
using following::FollowerLogic;
using State = FollowerLogic::State;

namespace {

// A truck with a bed 1.2 m high, driving straight or round a circle at a chosen speed; the vehicle
// is a point mass whose velocity follows the position controller's command (gain 0.8 plus the
// feed-forward, speed-limited) with a 0.3 s lag; the tracker's estimate is the truth with a small
// variance while "visible"; the sonar sees the bed when the vehicle is over the truck.
struct Scene {
    Eigen::Vector3f truck = Eigen::Vector3f(0.f, -50.f, -1.2f);
    Eigen::Vector3f truck_v = Eigen::Vector3f(0.f, 2.f, 0.f);
    float turn_rate = 0.f;  // rad/s, the truck's velocity turns at this rate
    Eigen::Vector3f p = Eigen::Vector3f(10.f, -40.f, -12.f);
    Eigen::Vector3f v = Eigen::Vector3f::Zero();
    Eigen::Vector3f seen_offset = Eigen::Vector3f::Zero();  // the follower sees the vehicle here
    uint64_t now = 1000000;
    uint64_t last_fix = 0;
    bool camera = true;
    bool truck_under_sonar_possible = true;
    bool contact_reads_ground = false;  // in contact the sonar reads about the height above ground
    bool landed = false, armed = true;
    bool confirmed = true;      // the tracker calls the track the truck's
    bool navigation_ok = true;  // the failsafe's navigation condition not raised
    bool touched_ground = false;
    float lowest_off_bed = 100.f;  // lowest height above the ground while not over the bed

    bool over() const { return (p.head<2>() - truck.head<2>()).norm() < 1.0f; }

    FollowerLogic::Inputs inputs() const {
        FollowerLogic::Inputs in;
        in.now_us = now;
        in.position = p + seen_offset;
        in.velocity = v;
        in.target.track.position = truck;
        in.target.track.velocity = truck_v;
        // The variance grows between detections, as the tracker's does.
        const float age = last_fix == 0 ? 0.f : static_cast<float>(now - last_fix) * 1e-6f;
        in.target.track.var_position = Eigen::Vector3f::Constant(0.3f + 0.2f * age * age);
        in.target.track.var_velocity = Eigen::Vector3f::Constant(0.05f);
        in.target.track.sigma_velocity = Eigen::Vector3f::Constant(0.2f);
        in.target.timestamp_us = now;
        in.target.last_correction_us = last_fix;
        in.target.initialised = last_fix != 0;
        in.target.confirmed = in.target.initialised && confirmed;
        in.navigation_ok = navigation_ok;
        const bool below = over() && truck_under_sonar_possible;
        in.sonar_distance_m = below ? -p.z() - 1.2f : -p.z();
        in.sonar_valid = in.sonar_distance_m > 0.12f && in.sonar_distance_m < 4.9f;
        if (contact_reads_ground && below && -p.z() - 1.2f < 0.3f) {
            in.sonar_distance_m = -p.z() - 0.2f;
            in.sonar_valid = true;
        }
        in.landed = landed;
        in.armed = armed;
        return in;
    }

    void step(const FollowerLogic::Outputs& out, float dt) {
        now += static_cast<uint64_t>(dt * 1e6f);
        if (turn_rate != 0.f) {
            const float c = std::cos(turn_rate * dt), s = std::sin(turn_rate * dt);
            truck_v = Eigen::Vector3f(c * truck_v.x() - s * truck_v.y(), s * truck_v.x() + c * truck_v.y(), 0.f);
        }
        truck += truck_v * dt;
        if (camera && now - last_fix >= 500000) last_fix = now;  // 2 Hz detections
        if (landed) {
            p += truck_v * dt;
        } else {
            Eigen::Vector3f cmd = 0.8f * (out.setpoint - p) + out.velocity_ff;
            if (out.speed_limit_m_s > 0.f && cmd.norm() > out.speed_limit_m_s) cmd *= out.speed_limit_m_s / cmd.norm();
            v += (dt / 0.3f) * (cmd - v);
            p += v * dt;
        }
        if (!over()) lowest_off_bed = std::fmin(lowest_off_bed, -p.z());
        if (p.z() >= 0.f) touched_ground = true;
        // Contact with the bed: moves with the truck.
        if (over() && p.z() > truck.z()) {
            p.z() = truck.z();
            landed = true;
        }
        if (out.request_disarm) armed = false;
    }
};

// Flies the scene until Done or the time runs out; returns the states seen.
struct Seen {
    bool state[7] = {};
    bool has(State s) const { return state[static_cast<int>(s)]; }
};
Seen fly(FollowerLogic& f, Scene& s, float seconds) {
    Seen seen;
    for (int k = 0; k < static_cast<int>(50 * seconds) && f.state() != State::Done; ++k) {
        const FollowerLogic::Outputs out = f.update(s.inputs());
        seen.state[static_cast<int>(f.state())] = true;
        s.step(out, 0.02f);
    }
    return seen;
}

// Runs until the follower is in the given state (or the time runs out).
void fly_until(FollowerLogic& f, Scene& s, State st, float seconds) {
    for (int k = 0; k < static_cast<int>(50 * seconds) && f.state() != st; ++k) s.step(f.update(s.inputs()), 0.02f);
}

// Flies until the follower commits to the touchdown (its yaw left free) and returns that tick's
// outputs; in: that tick's inputs. The scene is not stepped past the commit.
FollowerLogic::Outputs fly_to_commit(FollowerLogic& f, Scene& s, FollowerLogic::Inputs& in) {
    FollowerLogic::Outputs out;
    for (int k = 0; k < 50 * 120 && !out.yaw_free; ++k) {
        in = s.inputs();
        out = f.update(in);
        if (!out.yaw_free) s.step(out, 0.02f);
    }
    return out;
}

// A follower with FOL_COMMIT_DR on or off over a truck driving straight at 4 m/s, flown to its
// commit (fly_to_commit).
FollowerLogic::Outputs commit_over_truck(bool dead_reckoning, FollowerLogic& f, Scene& s, FollowerLogic::Inputs& in) {
    FollowerLogic::Config c;
    c.commit_dead_reckoning = dead_reckoning;
    f.configure(c);
    s.truck_v = Eigen::Vector3f(0.f, 4.f, 0.f);
    f.start(s.now);
    return fly_to_commit(f, s, in);
}

}  // namespace

TEST(Follower, SearchApproachFollowDescendLandDone) {
    FollowerLogic f;
    f.configure(FollowerLogic::Config{});
    Scene s;
    s.camera = false;
    f.start(s.now);
    FollowerLogic::Outputs out;
    for (int k = 0; k < 50 * 5; ++k) {  // 5 s without a track: searching with the gimbal sweeping
        out = f.update(s.inputs());
        s.step(out, 0.02f);
    }
    EXPECT_EQ(f.state(), State::Search);
    EXPECT_FALSE(out.gimbal_automatic);
    EXPECT_NEAR(s.p.z(), -12.f, 0.2f);
    s.camera = true;
    const Seen seen = fly(f, s, 120.f);
    EXPECT_EQ(f.state(), State::Done);
    for (State st : {State::Approach, State::Follow, State::Descend, State::Land}) EXPECT_TRUE(seen.has(st));
    EXPECT_FALSE(seen.has(State::Abort));
    EXPECT_LT((s.p.head<2>() - s.truck.head<2>()).norm(), 0.4f);
    EXPECT_FALSE(s.armed);
}

// Nothing assumes the truck's speed: at 6 m/s, and at 6 m/s round a 50 m circle, the vehicle
// catches up and lands near the bed's centre, without an abort and without going near the ground.
TEST(Follower, LandsOnAFastTurningTruck) {
    for (float turn : {0.f, 6.f / 50.f}) {
        FollowerLogic f;
        f.configure(FollowerLogic::Config{});
        Scene s;
        s.truck_v = Eigen::Vector3f(0.f, 6.f, 0.f);
        s.turn_rate = turn;
        f.start(s.now);
        const Seen seen = fly(f, s, 120.f);
        EXPECT_EQ(f.state(), State::Done) << "turn " << turn;
        EXPECT_FALSE(seen.has(State::Abort)) << "turn " << turn;
        EXPECT_LT((s.p.head<2>() - s.truck.head<2>()).norm(), 0.5f) << "turn " << turn;
        EXPECT_GT(s.lowest_off_bed, 4.f) << "turn " << turn;
    }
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
    EXPECT_FALSE(s.touched_ground);
    EXPECT_GT(highest_after_abort, 1.2f + 4.f);  // climbed back near the follow height
}

// A track that goes stale while following sends the follower back to search.
TEST(Follower, StaleTrackReturnsToSearch) {
    FollowerLogic f;
    f.configure(FollowerLogic::Config{});
    Scene s;
    f.start(s.now);
    fly_until(f, s, State::Follow, 8.f);
    ASSERT_EQ(f.state(), State::Follow);
    s.camera = false;
    fly_until(f, s, State::Search, 4.f);
    EXPECT_EQ(f.state(), State::Search);
}

// A track whose position variance is above the gate is not followed, nor one whose velocity is
// still too uncertain to intercept on: the camera stays on it (automatic) meanwhile.
TEST(Follower, VarianceGate) {
    FollowerLogic f;
    f.configure(FollowerLogic::Config{});
    Scene s;
    f.start(s.now);
    s.last_fix = s.now;
    FollowerLogic::Inputs in = s.inputs();
    in.target.track.var_position = Eigen::Vector3f::Constant(20.f);
    f.update(in);
    EXPECT_EQ(f.state(), State::Search);
    in.target.track.var_position = Eigen::Vector3f::Constant(0.5f);
    in.target.track.var_velocity = Eigen::Vector3f::Constant(9.f);
    const FollowerLogic::Outputs out = f.update(in);
    EXPECT_EQ(f.state(), State::Search);
    EXPECT_TRUE(out.gimbal_automatic);
    in.target.track.var_velocity = Eigen::Vector3f::Constant(0.5f);
    f.update(in);
    EXPECT_EQ(f.state(), State::Approach);
}

// Descent gate, scene "inside": over the bed and matching its speed, the height goes down at the
// descent speed. Scene "outside": the vehicle 1.5 m off the bed (the gate allows 1 m at 6 m), or
// matching position but 1.5 m/s faster than the truck: the height is held. Scene "lost": the
// camera stops; once the track's variance is past the gate's the height is held, and once the
// track is stale the vehicle climbs away.
TEST(Follower, DescendsInsideTheGateHoldsOutsideAbortsWhenLost) {
    FollowerLogic::Config c;
    FollowerLogic f;
    f.configure(c);
    Scene s;
    s.truck_v = Eigen::Vector3f(0.f, 4.2f, 0.f);
    f.start(s.now);
    fly_until(f, s, State::Descend, 60.f);
    ASSERT_EQ(f.state(), State::Descend);
    for (int k = 0; k < 50; ++k) s.step(f.update(s.inputs()), 0.02f);
    const float h0 = f.height_above_target();
    FollowerLogic::Outputs out;
    for (int k = 0; k < 50; ++k) {
        out = f.update(s.inputs());
        s.step(out, 0.02f);
    }
    EXPECT_EQ(out.gate, DescentGate::Verdict::Open);
    EXPECT_NEAR(f.height_above_target(), h0 - c.descend_speed_m_s, 0.05f);

    // Outside by position: the follower is shown the vehicle 2.5 m to the side.
    s.seen_offset = Eigen::Vector3f(2.5f, 0.f, 0.f);
    const float h1 = f.height_above_target();
    for (int k = 0; k < 50; ++k) {
        out = f.update(s.inputs());
        EXPECT_NE(out.gate, DescentGate::Verdict::Open);
        s.step(out, 0.02f);
    }
    EXPECT_FLOAT_EQ(f.height_above_target(), h1);
    EXPECT_EQ(f.state(), State::Descend);
    // Outside by speed: in place but 1.5 m/s faster than the truck.
    s.seen_offset.setZero();
    for (int k = 0; k < 50; ++k) {
        FollowerLogic::Inputs in = s.inputs();
        in.velocity += Eigen::Vector3f(0.f, 1.5f, 0.f);
        out = f.update(in);
        EXPECT_NE(out.gate, DescentGate::Verdict::Open);
        s.step(out, 0.02f);
    }
    EXPECT_FLOAT_EQ(f.height_above_target(), h1);
    // Lost: no detections; the height is held, then the track goes stale: abort (climb).
    FollowerLogic g;
    g.configure(c);
    Scene t;
    g.start(t.now);
    fly_until(g, t, State::Descend, 60.f);
    ASSERT_EQ(g.state(), State::Descend);
    t.camera = false;
    const uint64_t lost_at = t.last_fix;
    bool held = true;
    float h = g.height_above_target();
    while (g.state() == State::Descend && t.now < lost_at + 5000000u) {
        out = g.update(t.inputs());
        if (t.now > lost_at + 1200000u && g.height_above_target() < h) held = false;
        h = g.height_above_target();
        t.step(out, 0.02f);
    }
    EXPECT_TRUE(held);
    EXPECT_EQ(g.state(), State::Abort);
    EXPECT_EQ(g.aborts(), 1u);
}

// In the final metre a closed gate is an abort, not a hold: a gust puts the vehicle 0.8 m off the
// bed at 0.8 m above it; it climbs back to the follow height, counts the attempt, and the next
// attempt lands. The ground beside the truck is never approached.
TEST(Follower, FinalMetreGateFailureAbortsAndRetries) {
    FollowerLogic::Config c;
    FollowerLogic f;
    f.configure(c);
    Scene s;
    s.truck_v = Eigen::Vector3f(0.f, 4.2f, 0.f);
    f.start(s.now);
    FollowerLogic::Outputs out;
    for (int k = 0; k < 50 * 80 && !(f.state() == State::Land && -s.p.z() - 1.2f < 0.8f); ++k) {
        out = f.update(s.inputs());
        s.step(out, 0.02f);
    }
    ASSERT_EQ(f.state(), State::Land);
    s.p.x() += 0.8f;  // the gust
    fly_until(f, s, State::Abort, 1.f);
    EXPECT_EQ(f.state(), State::Abort);
    EXPECT_EQ(f.aborts(), 1u);
    EXPECT_FALSE(s.landed);
    const Seen seen = fly(f, s, 60.f);
    EXPECT_TRUE(seen.has(State::Follow));
    EXPECT_EQ(f.state(), State::Done);
    EXPECT_EQ(f.aborts(), 1u);
    EXPECT_LT((s.p.head<2>() - s.truck.head<2>()).norm(), 0.4f);
    EXPECT_GT(s.lowest_off_bed, 1.5f);
}

// In contact with the bed the SITL sonar read nonsense that looked like the ground (0.7 m on a
// 1 m bed); below the commit height the landing goes on regardless.
TEST(Follower, LandingCommittedLowOverTheBed) {
    FollowerLogic f;
    f.configure(FollowerLogic::Config{});
    Scene s;
    s.contact_reads_ground = true;
    f.start(s.now);
    const Seen seen = fly(f, s, 120.f);
    EXPECT_FALSE(seen.has(State::Abort));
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
    for (int k = 0; k < 50 * 120 && g.aborts() == 0; ++k) t.step(g.update(t.inputs()), 0.02f);
    EXPECT_GE(g.aborts(), 1u);
}

// Committed and not yet down, the vehicle flies onto the bed as the track had it at the commit,
// carried on at the velocity it had then: setpoint p_c + v_c t, feed-forward v_c, whatever the
// track says afterwards (from this close the camera sees nothing and the track's turn rate swings
// it). FOL_COMMIT_DR 0 keeps the vehicle's own velocity instead.
TEST(Follower, CommittedFliesOntoTheBedAsItWasAtTheCommit) {
    for (bool dead_reckoning : {true, false}) {
        FollowerLogic f;
        Scene s;
        FollowerLogic::Inputs in;
        FollowerLogic::Outputs out = commit_over_truck(dead_reckoning, f, s, in);
        ASSERT_TRUE(out.yaw_free) << dead_reckoning;
        const Eigen::Vector2f p_c = in.target.track.position.head<2>();
        const Eigen::Vector2f v_c = in.target.track.velocity.head<2>();
        const uint64_t t_c = in.now_us;
        int checked = 0;
        for (int k = 0; k < 50 && !s.landed; ++k) {
            s.step(out, 0.02f);
            in = s.inputs();
            if (in.landed) break;                                       // down: the vehicle's own velocity, friction does the rest
            in.target.track.velocity = Eigen::Vector3f(1.f, 4.f, 0.f);  // the track swings off
            out = f.update(in);
            const float t = static_cast<float>(in.now_us - t_c) * 1e-6f;
            if (dead_reckoning) {
                EXPECT_NEAR(out.setpoint.x(), p_c.x() + v_c.x() * t, 1e-4f);
                EXPECT_NEAR(out.setpoint.y(), p_c.y() + v_c.y() * t, 1e-3f);
                EXPECT_NEAR(out.velocity_ff.x(), v_c.x(), 1e-6f);
                EXPECT_NEAR(out.velocity_ff.y(), v_c.y(), 1e-6f);
            } else {
                EXPECT_NEAR(out.velocity_ff.x(), in.velocity.x(), 1e-6f);
                EXPECT_NEAR(out.velocity_ff.y(), in.velocity.y(), 1e-6f);
            }
            ++checked;
        }
        EXPECT_GT(checked, 3) << dead_reckoning;
    }
}

// A vehicle knocked sideways at the commit (0.5 m/s across the bed, as a late track correction
// leaves it): keeping its own velocity it drifts 0.5 m/s times the time to the bed, about 0.25 m
// (0.4 m at 0.8 m/s); flying onto the dead-reckoned bed the position loop takes most of it back.
TEST(Follower, CommittedDeadReckoningTakesBackAKnockAtTheCommit) {
    float offset[2] = {0.f, 0.f};
    for (int i = 0; i < 2; ++i) {
        FollowerLogic f;
        Scene s;
        FollowerLogic::Inputs in;
        FollowerLogic::Outputs out = commit_over_truck(i == 0, f, s, in);
        ASSERT_TRUE(out.yaw_free);
        s.v.x() += 0.5f;  // the knock
        for (int k = 0; k < 50 * 10 && !s.landed; ++k) {
            s.step(out, 0.02f);
            out = f.update(s.inputs());
        }
        ASSERT_TRUE(s.landed);
        offset[i] = (s.p.head<2>() - s.truck.head<2>()).norm();
    }
    EXPECT_GT(offset[1], 0.15f);
    EXPECT_LT(offset[0], 0.5f * offset[1]);
}

// The feed-forward is the track's velocity as it is, however fast (no clamp on the truck's speed),
// and the speed limit is the vehicle's own.
TEST(Follower, FeedForwardIsTheTracksVelocity) {
    FollowerLogic::Config c;
    FollowerLogic f;
    f.configure(c);
    Scene s;
    s.truck_v = Eigen::Vector3f(3.f, 9.f, 0.f);
    s.last_fix = s.now;
    f.start(s.now);
    FollowerLogic::Outputs out = f.update(s.inputs());
    ASSERT_EQ(f.state(), State::Approach);
    s.now += 20000;
    out = f.update(s.inputs());
    EXPECT_NEAR(out.velocity_ff.x(), 3.f, 1e-5f);
    EXPECT_NEAR(out.velocity_ff.y(), 9.f, 1e-5f);
    EXPECT_FLOAT_EQ(out.speed_limit_m_s, c.guidance.max_speed_m_s);
}

// Only a committed touchdown leaves the yaw free (the turning bed turns the vehicle with it);
// everywhere before, the setpoint holds the yaw.
TEST(Follower, YawLeftFreeOnlyOnceCommitted) {
    FollowerLogic::Config c;
    FollowerLogic f;
    f.configure(c);
    Scene s;
    f.start(s.now);
    int free_ticks = 0, held_in_land = 0;
    for (int k = 0; k < 50 * 120 && f.state() != State::Done; ++k) {
        const FollowerLogic::Inputs in = s.inputs();
        const FollowerLogic::Outputs out = f.update(in);
        const float height = in.target.track.position.z() - in.position.z();
        if (out.yaw_free) {
            ++free_ticks;
            EXPECT_EQ(f.state(), State::Land);
            EXPECT_LT(height, c.commit_height_m + 0.05f);
        } else if (f.state() == State::Land && height > c.commit_height_m + 0.05f) {
            ++held_in_land;
        }
        s.step(out, 0.02f);
    }
    EXPECT_EQ(f.state(), State::Done);
    EXPECT_GT(free_ticks, 0);
    EXPECT_GT(held_in_land, 0);
}

// In a bend the track's centripetal acceleration omega x v is fed forward (with FOL_ACC_FF),
// nothing without it.
TEST(Follower, FeedsTheTurnAccelerationForward) {
    for (bool on : {true, false}) {
        FollowerLogic::Config c;
        c.accel_feed_forward = on;
        FollowerLogic f;
        f.configure(c);
        Scene s;
        s.truck_v = Eigen::Vector3f(4.2f, 0.f, 0.f);
        s.last_fix = s.now;
        f.start(s.now);
        FollowerLogic::Inputs in = s.inputs();
        in.target.track.turn_rate = 0.084f;  // a 50 m bend at 4.2 m/s
        f.update(in);
        ASSERT_EQ(f.state(), State::Approach);
        s.now += 20000;
        in = s.inputs();
        in.target.track.turn_rate = 0.084f;
        const FollowerLogic::Outputs out = f.update(in);
        // Predicted to now along the bend (0 s ahead): v = (4.2, 0), a = omega x v = (0, 0.353).
        EXPECT_NEAR(out.accel_ff.x(), 0.f, 1e-3f);
        EXPECT_NEAR(out.accel_ff.y(), on ? 4.2f * 4.2f / 50.f : 0.f, 2e-3f);
        EXPECT_FLOAT_EQ(out.accel_ff.z(), 0.f);
    }
}

// Committed low over the bed, the truck surges away (the committed vehicle no longer steers by
// the track): it goes on down beside the truck, the sonar sees the road, and once lower than
// the bed's top the descent aborts upwards before the ground, then lands on the bed at a retry.
// Without the rule (an unreachable depth) the same scene ends on the road.
namespace {
Scene surge_after_commit(const FollowerLogic::Config& c, FollowerLogic& f) {
    Scene s;
    f.configure(c);
    f.start(s.now);
    bool surged = false;
    for (int k = 0; k < 50 * 200 && f.state() != State::Done && !s.touched_ground; ++k) {
        const FollowerLogic::Outputs out = f.update(s.inputs());
        if (!surged && f.state() == State::Land && s.truck.z() - s.p.z() < 0.3f && !s.landed) {
            s.truck_v += Eigen::Vector3f(0.f, 3.f, 0.f);
            surged = true;
        }
        s.step(out, 0.02f);
    }
    EXPECT_TRUE(surged);
    return s;
}
}  // namespace

TEST(Follower, CommittedDescentBesideTheTruckAbortsBeforeTheGround) {
    FollowerLogic f;
    const Scene s = surge_after_commit(FollowerLogic::Config{}, f);
    EXPECT_FALSE(s.touched_ground);
    EXPECT_GE(f.aborts(), 1u);
    EXPECT_GT(s.lowest_off_bed, 0.3f);
    EXPECT_EQ(f.state(), State::Done);
    EXPECT_LT((s.p.head<2>() - s.truck.head<2>()).norm(), 1.0f);

    FollowerLogic::Config no_rule;
    no_rule.below_bed_abort_m = 100.f;
    FollowerLogic g;
    const Scene t = surge_after_commit(no_rule, g);
    EXPECT_TRUE(t.touched_ground);
}

// The heading that faces the bed, on hand-made geometry: 6 m above a bed 5 m north and 5 m east
// (off the vertical by atan(7.07 / 6) = 0.867 rad) the vehicle faces north-east, pi/4; 6 m above
// a bed 0.3 m west (0.05 rad off the vertical, under the hold's 0.1) the heading is held; at
// 0.12 rad (between hold and release) the last decision stands either way.
TEST(Follower, FacingYawFacesTheBedAndHoldsItNearTheVertical) {
    bool facing = false;
    EXPECT_NEAR(following::facing_yaw({5.f, 5.f}, 6.f, 1.f, 0.1f, 0.15f, facing), 0.785398f, 1e-5f);
    EXPECT_TRUE(facing);
    EXPECT_FLOAT_EQ(following::facing_yaw({0.f, -0.3f}, 6.f, 1.f, 0.1f, 0.15f, facing), 1.f);
    EXPECT_FALSE(facing);
    const Eigen::Vector2f between(-6.f * std::tan(0.12f), 0.f);  // due south, 0.12 rad
    EXPECT_FLOAT_EQ(following::facing_yaw(between, 6.f, 1.f, 0.1f, 0.15f, facing), 1.f);
    facing = true;
    EXPECT_NEAR(following::facing_yaw(between, 6.f, 1.f, 0.1f, 0.15f, facing), 3.14159265f, 1e-5f);
}

// On the approach the heading is held (turning it when the bed passed under at the overshoot lost
// the bed: following at 2 m/s, 12 of 100 runs searched again, 40 s longer); over the truck
// (Follow) with the bed 2 m east, 6 m below (0.32 rad off the vertical), the yaw setpoint is its
// bearing, pi/2. With face_target off it is 0 (north) throughout, as the follower always asked.
TEST(Follower, FacesTheBedOverTheTruckNotOnTheApproach) {
    for (bool face : {true, false}) {
        FollowerLogic::Config c;
        c.face_target = face;
        c.face_rate_rad_s = 0.f;  // the heading at once, not turned to at a rate
        FollowerLogic f;
        f.configure(c);
        Scene s;
        s.last_fix = s.now;
        f.start(s.now);
        FollowerLogic::Outputs out = f.update(s.inputs());
        EXPECT_EQ(f.state(), State::Approach);
        EXPECT_FLOAT_EQ(out.yaw_rad, 0.f);
        fly_until(f, s, State::Follow, 60.f);
        ASSERT_EQ(f.state(), State::Follow);
        s.truck.x() = s.p.x();
        s.truck.y() = s.p.y() + 2.f;
        s.truck.z() = s.p.z() + 6.f;
        out = f.update(s.inputs());
        EXPECT_NEAR(out.yaw_rad, face ? 1.5707963f : 0.f, 1e-5f);
        EXPECT_FALSE(out.yaw_free);
    }
}

// The pursuit point is pursue_range_m from the bed on the line to the vehicle (a 3-4-5 triangle:
// 50 m away, 30 m is 0.6 of the way back from the bed), and the vehicle itself when it is nearer.
TEST(Follower, PursuitPointKeepsTheCameraRangeFromTheBed) {
    const Eigen::Vector2f bed(0.f, 0.f);
    const Eigen::Vector2f far = following::pursuit_point(Eigen::Vector2f(30.f, 40.f), bed, 30.f);
    EXPECT_NEAR(far.x(), 18.f, 1e-5f);
    EXPECT_NEAR(far.y(), 24.f, 1e-5f);
    const Eigen::Vector2f east = following::pursuit_point(Eigen::Vector2f(-100.f, 5.f), Eigen::Vector2f(0.f, 5.f), 30.f);
    EXPECT_NEAR(east.x(), -30.f, 1e-5f);
    EXPECT_NEAR(east.y(), 5.f, 1e-5f);
    const Eigen::Vector2f near = following::pursuit_point(Eigen::Vector2f(20.f, 0.f), bed, 30.f);
    EXPECT_FLOAT_EQ(near.x(), 20.f);
    EXPECT_FLOAT_EQ(near.y(), 0.f);
}

// Searching on a track too uncertain to intercept (its velocity), 80 m from the bed: the setpoint
// is at the search height FOL_PURSUE_RNG (50 m) from the bed towards the vehicle, the camera on
// the track. Six
// seconds after the last detection (stale, but within FOL_PURSUE_TIME) the bed is where the
// track's velocity has carried it (2 m/s north for 6 s: 12 m). Twelve seconds after, or with
// the pursuit off, the search holds its place and sweeps, as before.
TEST(Follower, SearchPursuesTheTracksPredictionAtTheCameraRange) {
    FollowerLogic::Config c;
    c.pursue_range_m = 50.f;
    FollowerLogic f;
    f.configure(c);
    Scene s;
    s.p = Eigen::Vector3f(0.f, 30.f, -12.f);
    f.start(s.now);
    s.last_fix = s.now;
    FollowerLogic::Inputs in = s.inputs();
    in.target.track.var_velocity = Eigen::Vector3f::Constant(9.f);
    FollowerLogic::Outputs out = f.update(in);
    ASSERT_EQ(f.state(), State::Search);
    EXPECT_TRUE(out.gimbal_automatic);
    EXPECT_NEAR(out.setpoint.x(), 0.f, 1e-4f);
    EXPECT_NEAR(out.setpoint.y(), -50.f + 50.f, 1e-4f);
    EXPECT_FLOAT_EQ(out.setpoint.z(), -c.search_height_m);

    in.now_us += 6000000;  // the track's state still the one of six seconds ago
    out = f.update(in);
    ASSERT_EQ(f.state(), State::Search);
    EXPECT_TRUE(out.gimbal_automatic);
    EXPECT_NEAR(out.setpoint.x(), 0.f, 1e-3f);
    EXPECT_NEAR(out.setpoint.y(), -50.f + 12.f + 50.f, 1e-3f);

    in.now_us += 6000000;  // twelve seconds: no prediction to fly to
    out = f.update(in);
    EXPECT_FALSE(out.gimbal_automatic);
    EXPECT_FLOAT_EQ(out.setpoint.x(), s.p.x());
    EXPECT_FLOAT_EQ(out.setpoint.y(), s.p.y());

    c.pursue_range_m = 0.f;
    FollowerLogic off;
    off.configure(c);
    off.start(s.now);
    in = s.inputs();
    in.target.track.var_velocity = Eigen::Vector3f::Constant(9.f);
    in.now_us += 3000000;
    out = off.update(in);
    EXPECT_FALSE(out.gimbal_automatic);
    EXPECT_FLOAT_EQ(out.setpoint.y(), s.p.y());
}

// The pursuit flies only to a confirmed track and only on a trusted fix: the same scene as
// above (a fresh track 80 m away whose velocity is too uncertain to intercept), unconfirmed (the
// tracker's word for stray detections) or with the failsafe's navigation condition raised, holds
// its place with the camera on the track; confirmed on a good fix, it pursues to 50 m from the bed.
TEST(Follower, PursuesOnlyAConfirmedTrackOnATrustedFix) {
    FollowerLogic::Config c;
    c.pursue_range_m = 50.f;
    for (int k = 0; k < 3; ++k) {
        FollowerLogic f;
        f.configure(c);
        Scene s;
        s.p = Eigen::Vector3f(0.f, 30.f, -12.f);
        s.confirmed = k != 0;
        s.navigation_ok = k != 1;
        f.start(s.now);
        s.last_fix = s.now;
        FollowerLogic::Inputs in = s.inputs();
        in.target.track.var_velocity = Eigen::Vector3f::Constant(9.f);
        const FollowerLogic::Outputs out = f.update(in);
        ASSERT_EQ(f.state(), State::Search) << k;
        EXPECT_TRUE(out.gimbal_automatic) << k;  // fresh: the camera stays on it all the same
        EXPECT_FLOAT_EQ(out.setpoint.x(), 0.f) << k;
        EXPECT_FLOAT_EQ(out.setpoint.y(), k == 2 ? -50.f + 50.f : s.p.y()) << k;
    }
}

// A fix lost (the failsafe's navigation condition) while descending over the bed: the height is
// held while the gate stays open, no lower than it was; in the Land phase before the commit it
// is an abort, upwards; with the fix back the descent resumes and lands.
TEST(Follower, LostFixHoldsTheDescentAndAbortsTheLanding) {
    FollowerLogic f;
    f.configure(FollowerLogic::Config{});
    Scene s;
    f.start(s.now);
    fly_until(f, s, State::Descend, 60.f);
    ASSERT_EQ(f.state(), State::Descend);
    for (int k = 0; k < 50; ++k) s.step(f.update(s.inputs()), 0.02f);  // 1 s of descent
    s.navigation_ok = false;
    const float held = f.height_above_target();
    ASSERT_GT(held, FollowerLogic::Config{}.land_height_m);
    for (int k = 0; k < 250; ++k) s.step(f.update(s.inputs()), 0.02f);
    EXPECT_EQ(f.state(), State::Descend);
    EXPECT_FLOAT_EQ(f.height_above_target(), held);
    s.navigation_ok = true;
    fly_until(f, s, State::Land, 30.f);
    ASSERT_EQ(f.state(), State::Land);
    s.navigation_ok = false;
    s.step(f.update(s.inputs()), 0.02f);
    EXPECT_EQ(f.state(), State::Abort);
    EXPECT_EQ(f.aborts(), 1u);
    s.navigation_ok = true;
    fly(f, s, 120.f);
    EXPECT_EQ(f.state(), State::Done);
    EXPECT_FALSE(s.touched_ground);
}
