#include "firmware/modules/position_control/position_control_module.hpp"

#include <gtest/gtest.h>

#include "module_fixture.hpp"

namespace {

// The module between its topics: a setpoint, a valid position, and the clock the test owns.
struct PositionModule : ::testing::Test, test_support::ModuleFixture {
    position_control::PositionControlModule module{context()};
    void SetUp() override { ASSERT_TRUE(module.init()); }
    void publish_position() {
        msg::VehicleLocalPosition lp;
        lp.timestamp_us = clock.now;
        lp.valid = true;
        topics.vehicle_local_position.publish(lp);
    }
    // One 50 Hz run after dt_us; true when it commanded a velocity.
    bool step(uint64_t dt_us) {
        clock.now += dt_us;
        publish_position();
        const uint32_t before = topics.velocity_setpoint.generation();
        module.update();
        return topics.velocity_setpoint.generation() != before;
    }
};

}  // namespace

// A setpoint older than POS_SP_TIMEOUT (1 s by default) is not acted on: whoever sent it has
// stopped, and the control module's own hold takes over. Until then it is flown.
TEST_F(PositionModule, StaleSetpointIsNotActedOn) {
    msg::PositionSetpoint sp;
    sp.timestamp_us = clock.now;
    sp.position_m[0] = 10.f;  // 10 m north of the vehicle at the origin
    topics.position_setpoint.publish(sp);
    ASSERT_TRUE(step(20000));                                           // taken in at this run: its age counts from here
    EXPECT_GT(topics.velocity_setpoint.latest().velocity_m_s[0], 0.f);  // towards it
    int commanded = 0;
    for (int k = 0; k < 49; ++k) commanded += step(20000) ? 1 : 0;  // to 0.98 s old
    EXPECT_EQ(commanded, 49);
    EXPECT_FALSE(step(40000));  // 1.02 s old: stale
    EXPECT_FALSE(step(500000));
    // A fresh setpoint is flown again at once.
    sp.timestamp_us = clock.now;
    topics.position_setpoint.publish(sp);
    EXPECT_TRUE(step(20000));
    // The timeout is the parameter's: at 0.1 s a setpoint is stale after 0.12 s.
    ASSERT_EQ(params.set("POS_SP_TIMEOUT", 0.1f), core::ParamSetResult::Ok);
    EXPECT_TRUE(step(20000));    // 0.02 s old
    EXPECT_FALSE(step(100000));  // 0.12 s old
}
