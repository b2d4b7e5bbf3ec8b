#include <gtest/gtest.h>

#include <cmath>

#include "firmware/modules/detection/frames.hpp"
#include "firmware/modules/gimbal/gimbal_module.hpp"
#include "module_fixture.hpp"

using gimbal::GimbalModule;

namespace {
struct GimbalTest : ::testing::Test, test_support::ModuleFixture {
    GimbalModule g{context()};
    void SetUp() override { ASSERT_TRUE(g.init()); }
};
}  // namespace

TEST_F(GimbalTest, ManualThenAutomaticPointsAtTarget) {
    // At once: the yaw servo's slew (GMB_YAW_RATE) is GimbalPointer's test's subject.
    ASSERT_EQ(params.set("GMB_YAW_RATE", 0.f), core::ParamSetResult::Ok);
    msg::GimbalRequest req;
    req.pitch_rad = -0.3f;
    req.yaw_rad = 0.7f;
    topics.gimbal_request.publish(req);
    g.update();
    EXPECT_FALSE(g.automatic());
    EXPECT_FLOAT_EQ(topics.gimbal_command.latest().pitch_rad, -0.3f);
    EXPECT_FLOAT_EQ(topics.gimbal_command.latest().yaw_rad, 0.7f);

    const Eigen::Quaternionf q(Eigen::AngleAxisf(-1.2f, Eigen::Vector3f::UnitZ()) *
                               Eigen::AngleAxisf(0.2f, Eigen::Vector3f::UnitY()));
    msg::VehicleAttitude att;
    att.q[0] = q.w();
    att.q[1] = q.x();
    att.q[2] = q.y();
    att.q[3] = q.z();
    topics.vehicle_attitude.publish(att);
    msg::VehicleLocalPosition lp;
    lp.position_m[2] = -10.f;
    lp.valid = true;
    topics.vehicle_local_position.publish(lp);
    msg::TargetPositionNedFiltered t;
    t.position_m[0] = 8.f;
    t.position_m[1] = -6.f;
    t.initialised = true;
    topics.target_position_ned_filtered.publish(t);
    req.automatic = true;
    topics.gimbal_request.publish(req);
    g.update();
    ASSERT_TRUE(g.automatic());
    const msg::GimbalCommand& c = topics.gimbal_command.latest();
    const Eigen::Vector3f axis = q * detection::camera_axis_body(c.pitch_rad, c.yaw_rad);
    const Eigen::Vector3f dir = Eigen::Vector3f(8.f, -6.f, 10.f).normalized();
    EXPECT_GT(axis.dot(dir), 0.99999f);
    // A manual command overrides the automatic mode again.
    g.set_command(-1.f, 0.f);
    g.update();
    EXPECT_FALSE(topics.gimbal_command.latest().automatic);
    EXPECT_FLOAT_EQ(topics.gimbal_command.latest().pitch_rad, -1.f);
}

TEST_F(GimbalTest, PitchClampedToGimbalRange) {
    g.set_command(-3.f, 0.f);
    g.update();
    EXPECT_NEAR(topics.gimbal_command.latest().pitch_rad, -2.0944f, 1e-4f);  // 30 degrees over nadir
    ASSERT_EQ(params.set("GMB_PITCH_MIN", -1.5708f), core::ParamSetResult::Ok);
    g.set_command(-3.f, 0.f);
    g.update();
    EXPECT_NEAR(topics.gimbal_command.latest().pitch_rad, -1.5708f, 1e-4f);
    g.set_command(2.f, 0.f);
    g.update();
    EXPECT_NEAR(topics.gimbal_command.latest().pitch_rad, 0.5f, 1e-6f);
}

// The track's state is for an instant 0.5 s ago and the bed drives north at 4 m/s: the camera
// looks at where it is now, 2 m further north, straight below the vehicle.
TEST_F(GimbalTest, PointsAtTheTrackPredictedToNow) {
    ASSERT_EQ(params.set("GMB_YAW_RATE", 0.f), core::ParamSetResult::Ok);
    msg::VehicleAttitude att;
    att.q[0] = 1.f;
    topics.vehicle_attitude.publish(att);
    msg::VehicleLocalPosition lp;
    lp.position_m[0] = 12.f;
    lp.position_m[1] = 3.f;
    lp.position_m[2] = -5.f;
    topics.vehicle_local_position.publish(lp);
    msg::TargetPositionNedFiltered t;
    t.timestamp_us = clock.now - 500000;
    t.position_m[0] = 10.f;
    t.position_m[1] = 3.f;
    t.position_m[2] = -1.f;
    t.velocity_m_s[0] = 4.f;
    t.initialised = true;
    topics.target_position_ned_filtered.publish(t);
    g.set_automatic();
    g.update();
    EXPECT_NEAR(topics.gimbal_command.latest().pitch_rad, -1.5707963f, 1e-5f);
    // And 2 s old: 8 m north of the vehicle's (10 + 8) - 12 = 6 m ahead, 4 m down: pitch -atan(4/6).
    t.timestamp_us = clock.now - 2000000;
    topics.target_position_ned_filtered.publish(t);
    g.update();
    EXPECT_NEAR(topics.gimbal_command.latest().pitch_rad, -std::atan(4.f / 6.f), 1e-5f);
    EXPECT_NEAR(topics.gimbal_command.latest().yaw_rad, 0.f, 1e-6f);
}

namespace {
// A level vehicle 10 m up at the origin and a track 10 m north on the ground, corrected lately
// (valid) or not.
void publish_scene(test_support::ModuleFixture& f, bool track_valid) {
    msg::VehicleAttitude att;
    att.q[0] = 1.f;
    f.topics.vehicle_attitude.publish(att);
    msg::VehicleLocalPosition lp;
    lp.position_m[2] = -10.f;
    lp.valid = true;
    f.topics.vehicle_local_position.publish(lp);
    msg::TargetPositionNedFiltered t;
    t.timestamp_us = f.clock.now;
    t.position_m[0] = 10.f;
    t.initialised = true;
    t.valid = track_valid;
    f.topics.target_position_ned_filtered.publish(t);
}
}  // namespace

// Before any command the gimbal watches: a valid track is looked at (45 degrees down, ahead)
// in whatever phase the mission is, and a coasting one no longer is: back to the rest pose.
TEST_F(GimbalTest, WatchesAValidTrackUntilCommanded) {
    ASSERT_EQ(params.set("GMB_YAW_RATE", 0.f), core::ParamSetResult::Ok);
    ASSERT_EQ(params.set("GMB_REST_PITCH", -0.4f), core::ParamSetResult::Ok);
    g.update();
    EXPECT_FLOAT_EQ(topics.gimbal_command.latest().pitch_rad, -0.4f);  // nothing to look at yet
    publish_scene(*this, true);
    g.update();
    EXPECT_NEAR(topics.gimbal_command.latest().pitch_rad, -0.78539816f, 1e-5f);
    EXPECT_NEAR(topics.gimbal_command.latest().yaw_rad, 0.f, 1e-6f);
    EXPECT_TRUE(topics.gimbal_command.latest().automatic);
    EXPECT_FALSE(g.automatic());  // watching is not the commanded automatic mode
    publish_scene(*this, false);
    g.update();
    EXPECT_FLOAT_EQ(topics.gimbal_command.latest().pitch_rad, -0.4f);
    EXPECT_FLOAT_EQ(topics.gimbal_command.latest().yaw_rad, 0.f);
}

// A manual command ends the watch for good: the valid track no longer moves the camera.
TEST_F(GimbalTest, ACommandEndsTheWatch) {
    ASSERT_EQ(params.set("GMB_YAW_RATE", 0.f), core::ParamSetResult::Ok);
    publish_scene(*this, true);
    g.set_command(-0.2f, 0.3f);
    g.update();
    g.update();
    EXPECT_FLOAT_EQ(topics.gimbal_command.latest().pitch_rad, -0.2f);
    EXPECT_FLOAT_EQ(topics.gimbal_command.latest().yaw_rad, 0.3f);
    EXPECT_FALSE(topics.gimbal_command.latest().automatic);
}

// GMB_WATCH 0: the camera rests until asked, as the course's gimbal does.
TEST_F(GimbalTest, WatchOffRestsUntilAsked) {
    ASSERT_EQ(params.set("GMB_WATCH", 0.f), core::ParamSetResult::Ok);
    publish_scene(*this, true);
    g.update();
    EXPECT_FLOAT_EQ(topics.gimbal_command.latest().pitch_rad, -0.5f);
    EXPECT_FALSE(topics.gimbal_command.latest().automatic);
}

// The commanded automatic mode keeps following a coasting track: the follower decides when the
// truck is lost and sweeps for it itself.
TEST_F(GimbalTest, CommandedAutomaticFollowsACoastingTrack) {
    ASSERT_EQ(params.set("GMB_YAW_RATE", 0.f), core::ParamSetResult::Ok);
    publish_scene(*this, false);
    g.set_automatic();
    g.update();
    EXPECT_NEAR(topics.gimbal_command.latest().pitch_rad, -0.78539816f, 1e-5f);
}

// A level vehicle 3 m above the bed, the bed 1 m behind it (south), the gimbal's yaw at 0
// (looking north) and its servo too slow to turn in one update (GMB_YAW_RATE 0.01 rad/s): the
// pitch for that yaw's plane is -atan2(3, -1) = -(pi - atan(3)) = -1.89255, over nadir, and the
// camera's axis is on the bed. With the gimbal's stop at straight down (GMB_PITCH_MIN -pi/2) the
// command is clamped there and the axis misses the bed by its angle from nadir, atan(1/3) =
// 0.32175 rad, past the image's half height (0.39 rad at HFOV 1 rad, 640x480) at 1.3 m behind.
TEST_F(GimbalTest, TiltsOverNadirToABedBehindTheYawsPlane) {
    ASSERT_EQ(params.set("GMB_YAW_RATE", 0.01f), core::ParamSetResult::Ok);
    for (float pitch_min : {-2.0944f, -1.5708f}) {
        ASSERT_EQ(params.set("GMB_PITCH_MIN", pitch_min), core::ParamSetResult::Ok);
        msg::VehicleAttitude att;
        att.q[0] = 1.f;
        topics.vehicle_attitude.publish(att);
        msg::VehicleLocalPosition lp;
        lp.position_m[2] = -4.f;
        lp.valid = true;
        topics.vehicle_local_position.publish(lp);
        msg::TargetPositionNedFiltered t;
        t.timestamp_us = clock.now;
        t.position_m[0] = -1.f;
        t.position_m[2] = -1.f;
        t.initialised = true;
        t.valid = true;
        topics.target_position_ned_filtered.publish(t);
        msg::GimbalRequest req;
        req.pitch_rad = -1.2f;
        req.yaw_rad = 0.f;
        topics.gimbal_request.publish(req);
        g.update();
        req.automatic = true;
        topics.gimbal_request.publish(req);
        g.update();
        const msg::GimbalCommand& c = topics.gimbal_command.latest();
        EXPECT_NEAR(c.yaw_rad, 0.f, 1e-3f);
        const Eigen::Vector3f axis = detection::camera_axis_body(c.pitch_rad, c.yaw_rad);
        const float miss = std::acos(std::fmin(1.f, axis.dot(Eigen::Vector3f(-1.f, 0.f, 3.f).normalized())));
        if (pitch_min < -1.6f) {
            EXPECT_NEAR(c.pitch_rad, -1.89255f, 1e-4f);
            EXPECT_LT(miss, 1e-3f);
        } else {
            EXPECT_NEAR(c.pitch_rad, -1.5708f, 1e-4f);
            EXPECT_NEAR(miss, 0.32175f, 1e-3f);
        }
    }
}
