#include "drivers/can_network/can_network_config.hpp"

#include <gtest/gtest.h>

#include "drivers/cyphal/cyphal_params.hpp"

TEST(CanNetworkConfig, DefaultsMatchTheDriversOwnDefaults) {
    core::ParamRegistry r;
    ASSERT_TRUE(r.add(kCyphalParams, kCyphalParamCount));
    can_network::CanNetworkConfig c = can_network::read_can_network_config(r);
    sonar::CyphalSonarConfig sonar_defaults;
    gimbal::CyphalGimbalConfig gimbal_defaults;
    EXPECT_EQ(c.node.node_id, 1);
    EXPECT_EQ(c.sonar.subject_id, sonar_defaults.subject_id);
    EXPECT_EQ(c.sonar.source_node_id, sonar_defaults.source_node_id);
    EXPECT_EQ(c.sonar.timeout_us, sonar_defaults.timeout_us);
    EXPECT_FLOAT_EQ(c.sonar.max_range_m, sonar_defaults.max_range_m);
    EXPECT_EQ(c.gimbal.command_subject_id, gimbal_defaults.command_subject_id);
    EXPECT_EQ(c.gimbal.status_subject_id, gimbal_defaults.status_subject_id);
    EXPECT_EQ(c.gimbal.command_period_us, gimbal_defaults.command_period_us);
    EXPECT_EQ(c.gimbal.timeout_us, gimbal_defaults.timeout_us);
}

TEST(CanNetworkConfig, ParametersReachTheConfigs) {
    core::ParamRegistry r;
    ASSERT_TRUE(r.add(kCyphalParams, kCyphalParamCount));
    r.set("CAN_NODE_ID", 42);
    r.set("CAN_SONAR_SUBJ", 2000);
    r.set("CAN_GMB_RATE_HZ", 25);
    r.set("CAN_SONAR_TMO_MS", 350);
    can_network::CanNetworkConfig c = can_network::read_can_network_config(r);
    EXPECT_EQ(c.node.node_id, 42);
    EXPECT_EQ(c.sonar.subject_id, 2000);
    EXPECT_EQ(c.gimbal.command_period_us, 40000u);
    EXPECT_EQ(c.sonar.timeout_us, 350000u);
}

TEST(CanNetworkConfig, VehicleBusParametersWhenPresent) {
    core::ParamRegistry r;
    ASSERT_TRUE(r.add(kCyphalParams, kCyphalParamCount));
    can_network::CanNetworkConfig without = can_network::read_can_network_config(r);
    EXPECT_EQ(without.nav.gyro_subject_id, nav::CyphalNavConfig{}.gyro_subject_id);
    ASSERT_TRUE(r.add(can_network::kVehicleBusParams, can_network::kVehicleBusParamCount));
    r.set("CAN_FIX_SUBJ", 777);
    r.set("CAN_ESC_SP_SUBJ", 888);
    r.set("CAN_NAV_NODE", 30);
    r.set("CAN_CAM_NODE", 31);
    r.set("CAN_CAM_SUBJ", 999);
    r.set("CAN_TGT_EST_SUBJ", 1234);
    r.set("CAN_MAG_SUBJ", 1444);
    can_network::CanNetworkConfig with = can_network::read_can_network_config(r);
    EXPECT_EQ(with.nav.fix_subject_id, 777);
    EXPECT_EQ(with.esc.setpoint_subject_id, 888);
    EXPECT_EQ(with.nav.source_node_id, 30);
    EXPECT_EQ(with.camera.source_node_id, 31);
    EXPECT_EQ(with.camera.subject_id, 999);
    EXPECT_EQ(with.telemetry.target_subject_id, 1234);
    EXPECT_EQ(with.mag.subject_id, 1444);
    EXPECT_EQ(with.mag.source_node_id, 30);  // the magnetometer speaks as the navigation node
    EXPECT_EQ(without.mag.subject_id, mag::CyphalMagConfig{}.subject_id);
    EXPECT_EQ(without.camera.subject_id, camera::CyphalCameraConfig{}.subject_id);
}
