#include <gtest/gtest.h>

#include "firmware/modules/detection/target_detector.hpp"
#include "module_fixture.hpp"

using detection::TargetDetector;

namespace {
struct DetectorTest : ::testing::Test, test_support::ModuleFixture {
    TargetDetector detector{topics.target_position_image, topics.vehicle_attitude, topics.vehicle_local_position,
                            topics.target_position_ned, params, clock};
    void SetUp() override { ASSERT_TRUE(detector.init()); }
};
}  // namespace

// Through the topics, with the vehicle's pose from vehicle_attitude/vehicle_local_position: a
// target projected into pixels comes back out on target_position_ned where it was.
TEST_F(DetectorTest, PublishesTargetInNed) {
    const Eigen::Quaternionf q(Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitZ()) *
                               Eigen::AngleAxisf(0.1f, Eigen::Vector3f::UnitX()));
    msg::VehicleAttitude att;
    att.q[0] = q.w();
    att.q[1] = q.x();
    att.q[2] = q.y();
    att.q[3] = q.z();
    topics.vehicle_attitude.publish(att);
    msg::VehicleLocalPosition lp;
    lp.position_m[0] = 3.f;
    lp.position_m[1] = -20.f;
    lp.position_m[2] = -15.f;
    lp.valid = true;
    topics.vehicle_local_position.publish(lp);

    detection::CameraPose pose;
    pose.q_body_to_ned = q;
    pose.vehicle_position_ned = Eigen::Vector3f(3.f, -20.f, -15.f);
    pose.gimbal_pitch_rad = -0.9f;
    pose.gimbal_yaw_rad = -0.3f;
    const Eigen::Vector3f target(12.f, -18.f, 0.f);
    float u, v, d;
    ASSERT_TRUE(detection::ned_to_image(detection::make_camera(1.0f, 640.f, 480.f), pose, target, u, v, d));
    msg::TargetPositionImage img{clock.now, u, v, d, 16.f, 16.f, 0.01f * d * d, -0.9f, -0.3f};
    topics.target_position_image.publish(img);
    detector.update();
    ASSERT_EQ(detector.published(), 1u);
    const msg::TargetPositionNed& out = topics.target_position_ned.latest();
    EXPECT_NEAR(out.position_m[0], 12.f, 1e-3f);
    EXPECT_NEAR(out.position_m[1], -18.f, 1e-3f);
    EXPECT_NEAR(out.position_m[2], 0.f, 1e-3f);
    // Symmetric, positive variances.
    EXPECT_FLOAT_EQ(out.covariance_m2[1], out.covariance_m2[3]);
    EXPECT_GT(out.covariance_m2[0], 0.f);
    // Nothing new: nothing published.
    detector.update();
    EXPECT_EQ(detector.published(), 1u);
}

TEST_F(DetectorTest, DropsImplausibleOrUnplacedDetections) {
    msg::TargetPositionImage img{clock.now, 300.f, 200.f, 10.f, 16.f, 16.f, 1.f, -0.5f, 0.f};
    topics.target_position_image.publish(img);
    detector.update();  // no vehicle position yet
    EXPECT_EQ(detector.rejected(), 1u);
    msg::VehicleLocalPosition lp;
    lp.valid = true;
    topics.vehicle_local_position.publish(lp);
    topics.vehicle_attitude.publish(msg::VehicleAttitude{});
    img.distance_m = -1.f;
    topics.target_position_image.publish(img);
    detector.update();
    EXPECT_EQ(detector.rejected(), 2u);
    img.distance_m = 10.f;
    img.gimbal_yaw_rad = NAN;
    topics.target_position_image.publish(img);
    detector.update();
    EXPECT_EQ(detector.rejected(), 3u);
    EXPECT_EQ(detector.published(), 0u);
    // A new focal length from the parameters is used at once.
    ASSERT_EQ(params.set("CAM_WIDTH", 1024.f), core::ParamSetResult::Ok);
    img.gimbal_yaw_rad = 0.f;
    topics.target_position_image.publish(img);
    detector.update();
    EXPECT_NEAR(detector.camera().focal_px, 937.20968f, 1e-3f);
    EXPECT_EQ(detector.published(), 1u);
}
