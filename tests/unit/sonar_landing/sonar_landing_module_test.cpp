#include <gtest/gtest.h>

#include "firmware/modules/position_control/position_control_module.hpp"
#include "firmware/modules/sonar_landing/sonar_landing_module.hpp"
#include "module_fixture.hpp"

using sonar_landing::SonarLandingModule;

namespace {
// The module in its phase, armed, on the ground at the origin, with one sonar sample whose
// usable range is the sensor's (the driver's CAN_SONAR_MIN_M / _MAX_M).
struct SonarLandingModuleTest : ::testing::Test, test_support::ModuleFixture {
    // The passes are planned with the position controller's gain (POS_GAIN, bound by name).
    position_control::PositionControlModule position_control{context()};
    SonarLandingModule module{context()};
    void SetUp() override { ASSERT_TRUE(position_control.init() && module.init()); }

    float climb_height_with_sonar_max(float max_range_m) {
        msg::DistanceSensor ds;
        ds.timestamp_us = clock.now;
        ds.distance_m = 0.1f;
        ds.min_range_m = 0.02f;
        ds.max_range_m = max_range_m;
        ds.valid = true;
        topics.distance_sensor.publish(ds);
        msg::VehicleStatus st;
        st.armed = true;
        topics.vehicle_status.publish(st);
        msg::VehicleLocalPosition lp;
        lp.valid = true;
        topics.vehicle_local_position.publish(lp);
        msg::MissionStatus ms;
        ms.phase = msg::MissionPhase::SonarLanding;
        ms.phase_seq = ++seq;
        topics.mission_status.publish(ms);
        module.update();
        return -topics.position_setpoint.latest().position_m[2];
    }
    uint32_t seq = 0;
};
}  // namespace

TEST_F(SonarLandingModuleTest, SearchHeightKeepsTheGroundInsideTheSensorsOwnRange) {
    ASSERT_EQ(params.set("SL_HEIGHT", 4.5f), core::ParamSetResult::Ok);
    // A 5 m sonar: 4.5 m leaves the ground 0.5 m inside its far end (0.1 m margin, 0.1 m mount).
    EXPECT_FLOAT_EQ(climb_height_with_sonar_max(5.f), 4.5f);
    // A 3 m sonar: at most 3 - 0.1 - 0.1 = 2.8 m, read from the sample, with no parameter of the
    // landing's own to keep in step with the driver's.
    EXPECT_FLOAT_EQ(climb_height_with_sonar_max(3.f), 2.8f);
}

TEST_F(SonarLandingModuleTest, TheRangeIsTheSensorsNotACopy) {
    EXPECT_FALSE(params.find("SL_RANGE_MIN").valid());
    EXPECT_FALSE(params.find("SL_RANGE_MAX").valid());
}
