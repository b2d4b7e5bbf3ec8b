#include <gtest/gtest.h>

#include <cmath>

#include "firmware/modules/control/attitude_controller.hpp"
#include "firmware/modules/control/control_module.hpp"
#include "firmware/modules/land_detector/land_detector_module.hpp"
#include "module_fixture.hpp"
#include "rigid_body.hpp"

using control::ControlModule;
using land_detector::LandDetectorModule;
using Mode = msg::VehicleStatus::Mode;
using Command = msg::VehicleCommand::Command;

namespace {

// The control and land detector modules flying the rigid body through the topics, with the true
// state as the estimate: take-off, hold, offboard velocity, land, disarm by the land detector.
struct ControlLoop : ::testing::Test, test_support::ModuleFixture {
    ControlModule control{context()};
    LandDetectorModule land{context()};
    test_support::RigidBody body;
    float max_throttle = 0.f;
    float min_throttle_in_flight = 1.f;
    int ticks = 0;

    void SetUp() override {
        ASSERT_TRUE(control.init());
        ASSERT_TRUE(land.init());
        body.on_ground = true;
    }

    void command(Command c, float param = 0.f) {
        msg::VehicleCommand m;
        m.timestamp_us = clock.now;
        m.command = c;
        m.param = param;
        topics.vehicle_command.publish(m);
    }

    float vz_bias = 0.f;  // added to the published vertical velocity: an estimate led astray
    bool sonar = false;   // publish distance_sensor (height above the ground) at 20 Hz
    void publish_state() {
        msg::VehicleAttitude att;
        att.timestamp_us = clock.now;
        att.q[0] = body.q.w();
        att.q[1] = body.q.x();
        att.q[2] = body.q.y();
        att.q[3] = body.q.z();
        for (int i = 0; i < 3; ++i) att.rates_rad_s[i] = body.w(i);
        topics.vehicle_attitude.publish(att);
        msg::VehicleLocalPosition lp;
        lp.timestamp_us = clock.now;
        for (int i = 0; i < 3; ++i) {
            lp.position_m[i] = body.p(i);
            lp.velocity_m_s[i] = body.v(i) + (i == 2 ? vz_bias : 0.f);
            lp.acceleration_m_s2[i] = body.a(i);
        }
        lp.valid = true;
        topics.vehicle_local_position.publish(lp);
        if (sonar && ticks % 12 == 0) {
            msg::DistanceSensor r;
            r.timestamp_us = clock.now;
            r.distance_m = -body.p.z();
            r.valid = r.distance_m > 0.02f && r.distance_m < 5.f;
            topics.distance_sensor.publish(r);
        }
    }

    // One base tick (4 ms): estimate, control, land detector at 50 Hz, physics.
    void tick() {
        clock.now += 4000;
        publish_state();
        control.update();
        if (ticks % 5 == 0) land.update();
        ++ticks;
        const msg::ActuatorOutputs& out = topics.actuator_outputs.latest();
        Eigen::Vector4f thr;
        for (int i = 0; i < 4; ++i) thr(i) = out.armed ? out.throttle[i] : 0.f;
        max_throttle = std::fmax(max_throttle, thr.maxCoeff());
        if (!body.on_ground) min_throttle_in_flight = std::fmin(min_throttle_in_flight, thr.minCoeff());
        body.step(thr, 0.004f);
    }
    void run_s(float s) {
        for (int k = 0; k < static_cast<int>(s * 250); ++k) tick();
    }
    void velocity(const Eigen::Vector3f& v, float yaw = 0.f) {
        msg::VelocitySetpoint sp;
        sp.timestamp_us = clock.now;
        for (int i = 0; i < 3; ++i) sp.velocity_m_s[i] = v(i);
        sp.yaw_rad = yaw;
        topics.velocity_setpoint.publish(sp);
    }
    float body_yaw() const { return control::yaw_of(body.q); }
};

}  // namespace

TEST_F(ControlLoop, TakeoffHoldOffboardLandDisarm) {
    run_s(0.5f);
    EXPECT_EQ(control.mode(), Mode::Disarmed);
    EXPECT_TRUE(topics.vehicle_land_detected.latest().landed);
    command(Command::Takeoff, 5.f);
    run_s(8.f);
    EXPECT_EQ(control.mode(), Mode::Hold);
    EXPECT_TRUE(topics.vehicle_status.latest().takeoff_done);
    EXPECT_FALSE(topics.vehicle_land_detected.latest().landed);
    run_s(4.f);
    EXPECT_NEAR(body.p.z(), -5.f, 0.3f);
    EXPECT_LT(body.p.head<2>().norm(), 0.3f);

    command(Command::Offboard);
    for (int k = 0; k < 250 * 6; ++k) {
        velocity(Eigen::Vector3f(2.f, 1.f, 0.f));
        tick();
    }
    EXPECT_EQ(control.mode(), Mode::Offboard);
    EXPECT_LT((body.v - Eigen::Vector3f(2.f, 1.f, 0.f)).norm(), 0.15f);
    // The setpoint stops coming: the vehicle falls back to hold and stops.
    run_s(4.f);
    EXPECT_EQ(control.mode(), Mode::Hold);
    EXPECT_LT(body.v.norm(), 0.2f);

    command(Command::Land);
    run_s(15.f);
    EXPECT_TRUE(body.on_ground);
    EXPECT_TRUE(topics.vehicle_land_detected.latest().landed);
    EXPECT_EQ(control.mode(), Mode::Disarmed);
    EXPECT_FALSE(topics.actuator_outputs.latest().armed);
    EXPECT_LE(max_throttle, 1.f);
    EXPECT_GE(min_throttle_in_flight, 0.f);
}

TEST_F(ControlLoop, RefusesCommandsThatDoNotFitTheMode) {
    command(Command::Offboard);  // on the ground
    run_s(0.1f);
    EXPECT_EQ(control.commands_rejected(), 1u);
    command(Command::Takeoff, 4.f);
    run_s(6.f);
    ASSERT_EQ(control.mode(), Mode::Hold);
    command(Command::Disarm);  // in flight
    run_s(0.1f);
    EXPECT_EQ(control.commands_rejected(), 2u);
    EXPECT_EQ(control.mode(), Mode::Hold);
    command(Command::Takeoff, NAN);
    run_s(0.1f);
    EXPECT_EQ(control.commands_rejected(), 3u);
    EXPECT_TRUE(topics.actuator_outputs.latest().armed);
}

// A NaN yaw leaves the yaw free: the vehicle keeps pointing where it points (here 1 rad, where an
// earlier setpoint turned it), not where the last hold had it (0).
TEST_F(ControlLoop, NanYawLeavesTheYawWhereItIs) {
    run_s(0.5f);
    command(Command::Takeoff, 5.f);
    run_s(10.f);
    ASSERT_EQ(control.mode(), Mode::Hold);
    command(Command::Offboard);
    for (int k = 0; k < 250 * 5; ++k) {
        velocity(Eigen::Vector3f::Zero(), 1.f);
        tick();
    }
    ASSERT_NEAR(body_yaw(), 1.f, 0.05f);
    for (int k = 0; k < 250 * 3; ++k) {
        velocity(Eigen::Vector3f::Zero(), NAN);
        tick();
    }
    EXPECT_EQ(control.mode(), Mode::Offboard);
    EXPECT_NEAR(body_yaw(), 1.f, 0.05f);
}

// Descend (the failsafe's "no position"): whatever the vehicle was doing horizontally, the
// control asks for no tilt and only for the commanded sink rate, and disarms on touchdown.
TEST_F(ControlLoop, DescendSinksLevelAtTheCommandedSpeedAndDisarmsOnTouchdown) {
    command(Command::Takeoff, 6.f);
    run_s(8.f);
    command(Command::Offboard);
    for (int k = 0; k < 250 * 3; ++k) {
        velocity(Eigen::Vector3f(3.f, 0.f, 0.f));
        tick();
    }
    ASSERT_GT(body.v.x(), 2.5f);
    command(Command::Descend, 0.0f);  // no speed: refused
    run_s(0.1f);
    EXPECT_EQ(control.mode(), Mode::Offboard);
    command(Command::Descend, 1.0f);
    run_s(0.1f);
    ASSERT_EQ(control.mode(), Mode::Descend);
    run_s(2.f);  // the sink rate settles
    float worst_tilt = 0.f;
    for (int k = 0; k < 250; ++k) {
        tick();
        const msg::AttitudeSetpoint& asp = topics.attitude_setpoint.latest();
        const Eigen::Quaternionf q(asp.q_d[0], asp.q_d[1], asp.q_d[2], asp.q_d[3]);
        const float tilt = std::acos(std::fmin(1.f, (q * Eigen::Vector3f::UnitZ()).z()));
        worst_tilt = std::fmax(worst_tilt, tilt);
    }
    EXPECT_LT(worst_tilt, 0.05f);  // level: it does not brake (it has no position to brake to)
    EXPECT_NEAR(body.v.z(), 1.0f, 0.1f);
    EXPECT_GT(body.v.x(), 1.0f);  // still drifting on (only drag slows it)
    run_s(10.f);
    EXPECT_TRUE(body.on_ground);
    EXPECT_EQ(control.mode(), Mode::Disarmed);
}

// Descend with an estimate that says the vehicle sinks 2 m/s slower than it does (a fix gone
// bad feeds it): on the estimate alone it comes down at 2.7 m/s; with the sonar's sink rate in
// its last 5 m it touches down near the commanded 0.7 m/s.
TEST_F(ControlLoop, DescendNearTheGroundSinksAtTheSonarsRateNotABadEstimates) {
    command(Command::Takeoff, 4.f);
    run_s(8.f);
    ASSERT_EQ(control.mode(), Mode::Hold);
    vz_bias = -2.f;
    sonar = true;
    command(Command::Descend, 0.7f);
    float touchdown_speed = 0.f;
    for (int k = 0; k < 250 * 20 && !body.on_ground; ++k) {
        touchdown_speed = body.v.z();
        tick();
    }
    ASSERT_TRUE(body.on_ground);
    EXPECT_NEAR(touchdown_speed, 0.7f, 0.25f);
}
