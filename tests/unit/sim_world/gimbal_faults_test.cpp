// Gimbal faults: stuck holds its angles, offline says so in its status (the SITL silences its
// CAN node from that; tests/unit/sitl checks the bus).
#include <gtest/gtest.h>

#include "sim_host/world/gimbal_model.hpp"

namespace {

TEST(SimGimbalFaults, StuckHoldsItsAnglesInTheWindowAndMovesAfter) {
    sim::GimbalConfig c;
    c.stuck = {1.0, 2.0};
    sim::GimbalModel g(c);
    g.command(-1.0, 0.5);
    const double dt = 0.002;
    double t = 0;
    for (; t < 0.2; t += dt) g.step(dt, t);  // 0.4 rad at 2 rad/s: still on its way
    EXPECT_NEAR(g.pitch(), -0.4, 1e-9);
    for (; t < 1.0 - 1e-9; t += dt) g.step(dt, t);
    const double pitch = g.pitch(), yaw = g.yaw();
    EXPECT_NEAR(pitch, -1.0, 1e-9);
    g.command(0.3, -0.5);  // told to move while stuck
    for (; t < 3.0 - 1e-9; t += dt) {
        g.step(dt, t);
        ASSERT_EQ(g.pitch(), pitch) << t;
        ASSERT_EQ(g.yaw(), yaw) << t;
    }
    for (; t < 4.0; t += dt) g.step(dt, t);
    EXPECT_NEAR(g.pitch(), 0.3, 1e-9);
    EXPECT_NEAR(g.yaw(), -0.5, 1e-9);
}

TEST(SimGimbalFaults, OfflineStatusInTheWindowOnly) {
    sim::GimbalConfig c;
    c.offline = {1.0, 2.0};
    const sim::GimbalModel g(c);
    EXPECT_TRUE(g.status(999999).online);
    EXPECT_FALSE(g.status(1000000).online);
    EXPECT_FALSE(g.status(2999999).online);
    EXPECT_TRUE(g.status(3000000).online);
    EXPECT_TRUE(sim::GimbalModel(sim::GimbalConfig{}).status(2000000).online);  // never, by default
}

}  // namespace
