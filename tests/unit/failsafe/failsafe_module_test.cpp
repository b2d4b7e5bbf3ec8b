#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "firmware/core/printer.hpp"
#include "firmware/modules/failsafe/failsafe_module.hpp"
#include "tests/unit/module_support/module_fixture.hpp"

using failsafe::FailsafeModule;
using msg::FailsafeAction;
using Command = msg::VehicleCommand::Command;
using Mode = msg::VehicleStatus::Mode;

namespace {

// A vehicle flying its mission, as the failsafe module sees it through the topics; the test
// plays the control module by taking the commands the failsafe sends.
struct Flight : test_support::ModuleFixture {
    FailsafeModule module{context()};
    Mode mode = Mode::Offboard;
    bool landed = false;
    bool fix_alive = true;
    float position[3] = {0.f, 0.f, -10.f};
    Command last_command = Command::None;
    float last_param = 0.f;
    uint32_t commands_seen = 0;

    Flight() {
        EXPECT_TRUE(module.init());
        estimator(true, true, true);
        msg::MissionStatus ms;
        ms.phase = msg::MissionPhase::Waypoints;
        ms.phase_seq = 3;
        topics.mission_status.publish(ms);
    }
    void estimator(bool tilt_aligned, bool yaw_aligned, bool healthy) {
        msg::EstimatorStatus es;
        es.tilt_aligned = tilt_aligned;
        es.yaw_aligned = yaw_aligned;
        es.healthy = healthy;
        topics.estimator_status.publish(es);
    }
    // 0.05 s: one failsafe period, with the sensors and the vehicle's answer.
    void step() {
        clock.now += 50000;
        msg::VehicleStatus vs;
        vs.timestamp_us = clock.now;
        vs.mode = mode;
        vs.armed = mode != Mode::Disarmed;
        topics.vehicle_status.publish(vs);
        msg::VehicleLandDetected ld;
        ld.landed = landed;
        topics.vehicle_land_detected.publish(ld);
        msg::VehicleLocalPosition lp;
        lp.valid = true;
        for (int i = 0; i < 3; ++i) lp.position_m[i] = position[i];
        topics.vehicle_local_position.publish(lp);
        if (fix_alive) topics.sensor_position_fix.publish(msg::SensorPositionFix{});
        module.update();
        while (topics.vehicle_command.generation() > commands_seen) {
            ++commands_seen;
            last_command = topics.vehicle_command.latest().command;
            last_param = topics.vehicle_command.latest().param;
            if (last_command == Command::Descend) mode = Mode::Descend;
            if (last_command == Command::Offboard) mode = Mode::Offboard;
            if (last_command == Command::Land) mode = Mode::Land;
            if (last_command == Command::Hold) mode = Mode::Hold;
            if (last_command == Command::Disarm) mode = Mode::Disarmed;
        }
    }
    void run(double seconds) {
        for (int k = 0; k < static_cast<int>(std::lround(seconds * 20)); ++k) step();
    }
    const msg::FailsafeStatus& status() const { return topics.failsafe_status.latest(); }
};

}  // namespace

TEST(FailsafeModule, ALostFixDescendsLevelAtTheSetSpeedAfterTimeoutAndHoldOff) {
    Flight f;
    ASSERT_EQ(f.params.set("FS_DESC_SPD", 1.2f), core::ParamSetResult::Ok);
    f.run(2.0);  // arms with a fix: home set, all healthy
    EXPECT_EQ(f.status().action, FailsafeAction::None);
    f.fix_alive = false;
    // FS_POS_TMO 1 s, then FS_NAV_HOLD 1 s: nothing before 2 s without a fix.
    f.run(1.9);
    EXPECT_EQ(f.status().action, FailsafeAction::None);
    EXPECT_EQ(f.mode, Mode::Offboard);
    f.run(0.2);
    EXPECT_EQ(f.status().action, FailsafeAction::Descend);
    EXPECT_EQ(f.last_command, Command::Descend);
    EXPECT_FLOAT_EQ(f.last_param, 1.2f);
    EXPECT_TRUE(f.status().mission_ended);
    ASSERT_EQ(f.module.event_count(), 1u);
    EXPECT_EQ(f.module.events()[0].condition, msg::FailsafeCondition::Navigation);
    EXPECT_EQ(f.module.events()[0].action, FailsafeAction::Descend);
    // The fix coming back does not stop the descent.
    f.fix_alive = true;
    f.run(1.0);
    EXPECT_EQ(f.status().action, FailsafeAction::Descend);
    EXPECT_EQ(f.mode, Mode::Descend);
}

TEST(FailsafeModule, OutsideTheFenceItReturnsHomeAtTheReturnHeightAndLands) {
    Flight f;
    ASSERT_EQ(f.params.set("FS_FENCE_R", 50.f), core::ParamSetResult::Ok);
    ASSERT_EQ(f.params.set("FS_RTL_ALT", 20.f), core::ParamSetResult::Ok);
    f.run(1.0);  // home at (0, 0, -10): where it was first armed
    f.position[0] = 60.f;
    f.step();
    EXPECT_EQ(f.status().action, FailsafeAction::Return);
    EXPECT_EQ(f.mode, Mode::Offboard);
    const msg::PositionSetpoint& climb = f.topics.position_setpoint.latest();
    EXPECT_FLOAT_EQ(climb.position_m[0], 60.f);
    EXPECT_FLOAT_EQ(climb.position_m[2], -30.f);  // 20 m above home, which was 10 m up
    EXPECT_FLOAT_EQ(climb.max_speed_m_s, 5.f);
    EXPECT_TRUE(std::isnan(climb.yaw_rad));
    f.position[2] = -30.f;
    f.step();
    const msg::PositionSetpoint& transit = f.topics.position_setpoint.latest();
    EXPECT_FLOAT_EQ(transit.position_m[0], 0.f);
    EXPECT_FLOAT_EQ(transit.position_m[1], 0.f);
    f.position[0] = 0.5f;  // over home, inside the fence again: the return goes on to land
    f.step();
    EXPECT_EQ(f.last_command, Command::Land);
    EXPECT_EQ(f.status().action, FailsafeAction::Return);
    f.landed = true;
    f.mode = Mode::Disarmed;  // the control module disarms on touchdown
    f.step();
    EXPECT_EQ(f.status().action, FailsafeAction::None);
}

TEST(FailsafeModule, DisarmLandsFirstThenDisarmsOnTheGround) {
    Flight f;
    ASSERT_EQ(f.params.set("FS_FENCE_R", 50.f), core::ParamSetResult::Ok);
    ASSERT_EQ(f.params.set("FS_FENCE_ACT", 6.f), core::ParamSetResult::Ok);
    f.run(1.0);
    f.position[0] = 80.f;
    f.step();
    EXPECT_EQ(f.last_command, Command::Land);
    f.mode = Mode::Idle;  // touched down, motors at idle (a control module that did not disarm)
    f.landed = true;
    f.step();
    EXPECT_EQ(f.last_command, Command::Disarm);
}

TEST(FailsafeModule, ASonarLostHoldPausesTheLandingAndHandsBackWhenItIsHeard) {
    Flight f;
    ASSERT_EQ(f.params.set("FS_SON_ACT", 2.f), core::ParamSetResult::Ok);
    msg::MissionStatus ms;
    ms.phase = msg::MissionPhase::SonarLanding;
    ms.phase_seq = 4;
    f.topics.mission_status.publish(ms);
    for (int k = 0; k < 10; ++k) {
        f.topics.distance_sensor.publish(msg::DistanceSensor{});
        f.step();
    }
    f.run(2.05);  // silent for FS_SON_TMO 1 s + FS_SON_HOLD 1 s
    EXPECT_EQ(f.status().action, FailsafeAction::Hold);
    EXPECT_TRUE(f.status().mission_paused);
    EXPECT_EQ(f.mode, Mode::Hold);
    f.topics.distance_sensor.publish(msg::DistanceSensor{});
    f.step();
    EXPECT_EQ(f.status().action, FailsafeAction::None);
    EXPECT_FALSE(f.status().mission_paused);
    EXPECT_FALSE(f.status().mission_ended);
}

TEST(FailsafeModule, TheConsoleShowsTheTableAndWhatHappened) {
    Flight f;
    ASSERT_EQ(f.params.set("FS_FENCE_R", 50.f), core::ParamSetResult::Ok);
    f.run(1.0);
    f.position[0] = 60.f;
    f.step();
    char buf[2048];
    core::BufferPrinter out(buf, sizeof buf);
    core::Args args;
    args.word[0] = "failsafe";
    args.count = 1;
    const core::ConsoleCommand c = f.module.console_command();
    EXPECT_TRUE(c.run(c.context, args, out));
    const std::string text = out.text();
    EXPECT_NE(text.find("action return, mission ended, 1 triggered"), std::string::npos) << text;
    EXPECT_NE(text.find("geofence     TRIGGERED"), std::string::npos) << text;
    EXPECT_NE(text.find("navigation   clear"), std::string::npos) << text;
    EXPECT_NE(text.find("geofence     return"), std::string::npos) << text;  // the event line
    args.word[1] = "now";
    args.count = 2;
    EXPECT_FALSE(c.run(c.context, args, out));  // usage error, counted by the console
}

TEST(FailsafeModule, NavigationIsLostWithTheTiltOrTheFixesPositionNotTheHeadingOrTheVelocity) {
    Flight f;
    f.estimator(true, false, false);  // no compass: the heading aligns once the vehicle moves
    f.run(3.0);
    EXPECT_EQ(f.status().raised_mask, 0u);
    f.estimator(true, true, false);  // unhealthy for the fix's velocity alone: still navigating
    f.step();
    EXPECT_EQ(f.status().raised_mask, 0u);
    msg::EstimatorStatus es;  // the fix's position refused: lost
    es.tilt_aligned = es.yaw_aligned = true;
    es.test_ratio_position = 1.5f;
    f.topics.estimator_status.publish(es);
    f.step();
    EXPECT_EQ(f.status().raised_mask, 1u << static_cast<int>(msg::FailsafeCondition::Navigation));
    f.estimator(false, false, false);
    f.step();
    EXPECT_EQ(f.status().raised_mask, 1u << static_cast<int>(msg::FailsafeCondition::Navigation));
}
