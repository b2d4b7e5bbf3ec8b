#include <gtest/gtest.h>

#include "firmware/modules/detection/frames.hpp"
#include "firmware/modules/gimbal/gimbal_controller.hpp"
#include "module_fixture.hpp"

using gimbal::GimbalController;

namespace {
struct GimbalTest : ::testing::Test, test_support::ModuleFixture {
    GimbalController g{topics.gimbal_request, topics.target_position_ned_filtered, topics.vehicle_attitude,
                       topics.vehicle_local_position, topics.gimbal_command, params, clock};
    void SetUp() override { ASSERT_TRUE(g.init()); }
};
}  // namespace

TEST_F(GimbalTest, ManualThenAutomaticPointsAtTarget) {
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
    EXPECT_NEAR(topics.gimbal_command.latest().pitch_rad, -1.5708f, 1e-4f);
    g.set_command(2.f, 0.f);
    g.update();
    EXPECT_NEAR(topics.gimbal_command.latest().pitch_rad, 0.5f, 1e-6f);
}
