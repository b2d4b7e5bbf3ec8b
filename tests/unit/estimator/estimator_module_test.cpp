#include "firmware/modules/estimator/estimator_module.hpp"

#include <gtest/gtest.h>

#include "module_fixture.hpp"

namespace {

// The estimator task between its topics, fed IMU samples at rest.
struct EstimatorTask : ::testing::Test, test_support::ModuleFixture {
    estimator::EstimatorModule module{context()};
    void SetUp() override { ASSERT_TRUE(module.init()); }
    // One sample stamped t_us; true when the task published an attitude from it.
    bool sample(uint64_t t_us) {
        clock.now = t_us;
        msg::SensorImu imu;
        imu.timestamp_us = t_us;
        imu.accel_m_s2[2] = -9.80665f;
        topics.sensor_imu.publish(imu);
        const uint32_t before = topics.vehicle_attitude.generation();
        module.update();
        return topics.vehicle_attitude.generation() != before;
    }
};

}  // namespace

// A gap in the IMU stream longer than 50 ms (a bus glitch, a board stall) is not integrated as
// one long step: the sample after it is counted as rejected and only restarts the clock; the
// next one, 4 ms later, is used again. A repeated timestamp is rejected as well.
TEST_F(EstimatorTask, ImuGapIsNotIntegratedAsOneStep) {
    uint64_t t = 1000000;
    sample(t);  // the first only starts the clock
    for (int k = 0; k < 10; ++k) EXPECT_TRUE(sample(t += 4000));
    EXPECT_EQ(module.rejected(), 0u);
    EXPECT_FALSE(sample(t += 200000));  // 0.2 s later
    EXPECT_EQ(module.rejected(), 1u);
    EXPECT_TRUE(sample(t += 4000));
    EXPECT_FALSE(sample(t));  // the same timestamp again
    EXPECT_EQ(module.rejected(), 2u);
    EXPECT_TRUE(sample(t += 40000));  // a long step under the limit is used
    EXPECT_EQ(module.rejected(), 2u);
}
