#include <gtest/gtest.h>

#include "firmware/modules/detection/detection_module.hpp"
#include "module_fixture.hpp"

using detection::DetectionModule;

namespace {
struct DetectorTest : ::testing::Test, test_support::ModuleFixture {
    DetectionModule detector{context()};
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

// The detection arrives 0.1 s after its exposure while the vehicle flies north at 6 m/s and
// yaws at 0.5 rad/s: placed with the pose of the exposure (from the pose history) the target
// comes back where it is; placed with the current pose (0.08 s on) it would be 0.3 m off.
TEST_F(DetectorTest, PlacesADelayedDetectionWithThePoseOfItsExposure) {
    const detection::CameraModel cam = detection::make_camera(1.0f, 640.f, 480.f);
    const Eigen::Vector3f target(20.f, -10.f, -1.f);
    auto pose_at = [](uint64_t t_us) -> detection::CameraPose {
        const float t = static_cast<float>(t_us) * 1e-6f;
        detection::CameraPose p;
        p.q_body_to_ned = Eigen::Quaternionf(Eigen::AngleAxisf(0.5f * t, Eigen::Vector3f::UnitZ()) *
                                             Eigen::AngleAxisf(0.15f, Eigen::Vector3f::UnitX()));
        p.vehicle_position_ned = Eigen::Vector3f(6.f * t, -14.f, -8.f);
        p.gimbal_pitch_rad = -0.7f;
        return p;
    };
    uint64_t exposure = 0;
    for (int k = 0; k < 40; ++k) {  // 2 s of 20 Hz detector ticks
        clock.now += 50000u;
        const detection::CameraPose p = pose_at(clock.now);
        msg::VehicleAttitude att;
        att.timestamp_us = clock.now;
        att.q[0] = p.q_body_to_ned.w();
        att.q[1] = p.q_body_to_ned.x();
        att.q[2] = p.q_body_to_ned.y();
        att.q[3] = p.q_body_to_ned.z();
        topics.vehicle_attitude.publish(att);
        msg::VehicleLocalPosition lp;
        lp.timestamp_us = clock.now;
        for (int i = 0; i < 3; ++i) lp.position_m[i] = p.vehicle_position_ned(i);
        lp.valid = true;
        topics.vehicle_local_position.publish(lp);
        if (k == 30) {
            exposure = clock.now - 100000u + 20000u;  // between two pose samples
            detection::CameraPose then = pose_at(exposure);
            const Eigen::Vector3f d = then.q_body_to_ned.inverse() * (target - then.vehicle_position_ned);
            then.gimbal_yaw_rad = std::atan2(d.y(), d.x());
            float u, v, dist;
            ASSERT_TRUE(detection::ned_to_image(cam, then, target, u, v, dist));
            topics.target_position_image.publish(msg::TargetPositionImage{
                exposure, u, v, dist, 16.f, 16.f, 0.01f * dist * dist, then.gimbal_pitch_rad, then.gimbal_yaw_rad});
            detector.update();
            ASSERT_EQ(detector.published(), 1u);
            const msg::TargetPositionNed& out = topics.target_position_ned.latest();
            EXPECT_EQ(out.timestamp_us, exposure);
            const Eigen::Vector3f got(out.position_m[0], out.position_m[1], out.position_m[2]);
            EXPECT_LT((got - target).norm(), 0.05f);
            detection::CameraPose now = pose_at(clock.now);
            now.gimbal_pitch_rad = then.gimbal_pitch_rad;
            now.gimbal_yaw_rad = then.gimbal_yaw_rad;
            const detection::ImageMeasurement m{u, v, dist, 16.f, 16.f, 0.01f * dist * dist};
            EXPECT_GT((detection::image_to_ned(cam, m, now).position - target).norm(), 0.3f);
            continue;
        }
        detector.update();
    }
    // An exposure older than the history reaches (0.8 s) has no pose: dropped and counted.
    topics.target_position_image.publish(
        msg::TargetPositionImage{clock.now - 1000000u, 320.f, 240.f, 10.f, 16.f, 16.f, 1.f, -0.7f, 0.f});
    detector.update();
    EXPECT_EQ(detector.rejected(), 1u);
    EXPECT_EQ(detector.published(), 1u);
}
