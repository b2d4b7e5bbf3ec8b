#include <gtest/gtest.h>

#include "firmware/modules/mission/mission_sequencer.hpp"

using mission::MissionSequencer;
using msg::MissionPhase;
using Command = msg::VehicleCommand::Command;

namespace {
// A minimal vehicle: Takeoff takes 3 updates, then holds; Offboard is accepted at once.
struct Vehicle {
    bool armed = false, in_takeoff = false, takeoff_done = false, in_offboard = false;
    int takeoff_steps = 0;
    void apply(const MissionSequencer::Outputs& o) {
        if (o.command == Command::Takeoff && !in_takeoff) {
            armed = true;
            in_takeoff = true;
            takeoff_done = false;
            in_offboard = false;
            takeoff_steps = 0;
        }
        if (o.command == Command::Offboard) in_offboard = true;
        if (in_takeoff && ++takeoff_steps >= 3) {
            in_takeoff = false;
            takeoff_done = true;
        }
    }
};
}  // namespace

TEST(MissionSequencer, FullMissionHandsOverPhaseByPhase) {
    MissionSequencer m;
    Vehicle v;
    uint64_t t = 1000;
    m.start_full(t);
    EXPECT_EQ(m.phase(), MissionPhase::Takeoff);
    MissionSequencer::Inputs in;
    auto step = [&](uint32_t report_seq, bool done) {
        in.now_us = (t += 100000);
        in.armed = v.armed;
        in.in_takeoff = v.in_takeoff;
        in.takeoff_done = v.takeoff_done;
        in.in_offboard = v.in_offboard;
        in.report_seq = report_seq;
        in.report_done = done;
        v.apply(m.update(in));
    };
    for (int i = 0; i < 10 && m.phase() == MissionPhase::Takeoff; ++i) step(0, false);
    ASSERT_EQ(m.phase(), MissionPhase::Waypoints);
    step(0, false);
    EXPECT_TRUE(v.in_offboard);
    // A "done" that belongs to an older phase_seq is ignored.
    step(m.phase_seq() - 1, true);
    EXPECT_EQ(m.phase(), MissionPhase::Waypoints);
    step(m.phase_seq(), true);
    ASSERT_EQ(m.phase(), MissionPhase::SonarLanding);
    step(m.phase_seq(), false);
    // The sonar landing ends disarmed on the platform.
    v.armed = false;
    v.in_offboard = false;
    step(m.phase_seq(), true);
    ASSERT_EQ(m.phase(), MissionPhase::Retakeoff);
    // It rests on the platform (3 s by default) before the take-off command goes out.
    for (int i = 0; i < 25; ++i) step(0, false);
    EXPECT_FALSE(v.armed);
    EXPECT_EQ(m.phase(), MissionPhase::Retakeoff);
    for (int i = 0; i < 20 && m.phase() == MissionPhase::Retakeoff; ++i) step(0, false);
    ASSERT_EQ(m.phase(), MissionPhase::TargetFollowing);
    EXPECT_TRUE(v.armed);
    step(m.phase_seq(), true);
    EXPECT_EQ(m.phase(), MissionPhase::Done);
}

TEST(MissionSequencer, SinglePhaseTakesOffFirstWhenOnGround) {
    MissionSequencer m;
    m.start_phase(MissionPhase::SonarLanding, 0, false);
    EXPECT_EQ(m.phase(), MissionPhase::Takeoff);
    Vehicle v;
    MissionSequencer::Inputs in;
    for (int i = 1; i < 10 && m.phase() == MissionPhase::Takeoff; ++i) {
        in.now_us = i * 100000u;
        in.armed = v.armed;
        in.in_takeoff = v.in_takeoff;
        in.takeoff_done = v.takeoff_done;
        v.apply(m.update(in));
    }
    EXPECT_EQ(m.phase(), MissionPhase::SonarLanding);
    in.report_seq = m.phase_seq();
    in.report_done = true;
    m.update(in);
    EXPECT_EQ(m.phase(), MissionPhase::Done);  // alone: no hand-over to the next phase
}

TEST(MissionSequencer, FailureStopsTheMissionAndAbortIdles) {
    MissionSequencer m;
    m.start_phase(MissionPhase::TargetFollowing, 0, true);
    EXPECT_EQ(m.phase(), MissionPhase::TargetFollowing);
    MissionSequencer::Inputs in;
    in.armed = true;
    in.report_seq = m.phase_seq();
    in.report_failed = true;
    m.update(in);
    EXPECT_EQ(m.phase(), MissionPhase::Failed);
    m.abort(5);
    EXPECT_EQ(m.phase(), MissionPhase::Idle);
}

TEST(MissionSequencer, AFailsafeHoldSuspendsThePhaseAndResumeStartsItAgain) {
    MissionSequencer m;
    m.start_phase(MissionPhase::SonarLanding, 1000, true);
    const uint32_t seq = m.phase_seq();
    m.suspend(2000);
    EXPECT_EQ(m.phase(), MissionPhase::Failsafe);
    MissionSequencer::Inputs in;
    in.now_us = 3000;
    in.armed = true;
    in.landed = false;
    EXPECT_EQ(m.update(in).command, Command::None);  // the failsafe module commands the vehicle
    m.suspend(3500);                                 // again: still the sonar landing that resumes
    m.resume(4000);
    EXPECT_EQ(m.phase(), MissionPhase::SonarLanding);
    EXPECT_GT(m.phase_seq(), seq);  // a new run: the module's late reports of the old one are ignored
    m.resume(5000);                 // nothing suspended: nothing happens
    EXPECT_EQ(m.phase(), MissionPhase::SonarLanding);
}

TEST(MissionSequencer, AFailsafeThatEndsTheMissionFailsItAndLeavesIdleAndDoneAlone) {
    MissionSequencer m;
    m.start_full(1000);
    m.suspend(2000);
    m.fail(3000);
    EXPECT_EQ(m.phase(), MissionPhase::Failed);
    m.resume(4000);
    EXPECT_EQ(m.phase(), MissionPhase::Failed);
    MissionSequencer idle;
    idle.suspend(1000);
    idle.fail(2000);
    EXPECT_EQ(idle.phase(), MissionPhase::Idle);
}
