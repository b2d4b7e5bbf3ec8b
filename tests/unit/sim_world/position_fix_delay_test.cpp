#include <gtest/gtest.h>

#include "sim_host/world/delay_line.hpp"
#include "sim_host/world/position_fix_model.hpp"
#include "sim_host/world/simulation.hpp"

namespace {

using sim::Vec3;

TEST(SimDelayLine, HandsSamplesOnInOrderWhenDue) {
    sim::DelayLine<int, 3> line;
    int out = 0;
    EXPECT_FALSE(line.pop_due(100, out));
    line.push(10, 1);
    line.push(20, 2);
    EXPECT_FALSE(line.pop_due(9, out));
    ASSERT_TRUE(line.pop_due(25, out));
    EXPECT_EQ(out, 1);
    ASSERT_TRUE(line.pop_due(25, out));
    EXPECT_EQ(out, 2);
    EXPECT_FALSE(line.pop_due(25, out));
    for (int k = 0; k < 4; ++k) line.push(30 + k, 10 + k);  // one more than it holds
    EXPECT_EQ(line.dropped(), 1u);
    ASSERT_TRUE(line.pop_due(100, out));
    EXPECT_EQ(out, 11);  // the oldest went
}

// A fix measured at t reaches the reader at t + delay, stamped t, with the truth of time t.
TEST(SimPositionFixDelay, MeasuredAtTArrivesAtTPlusDelayStampedT) {
    sim::PositionFixConfig c;
    c.position_noise_m = c.velocity_noise_m_s = 0.0;
    c.rate_hz = 10.0;
    c.delay_s = 0.1;
    sim::Rng rng(1);
    sim::PositionFixModel fix(c, rng);
    hal::PositionFixSample s;
    int delivered = 0;
    for (uint64_t now = 2000; now <= 1000000; now += 2000) {
        const Vec3 truth(static_cast<double>(now) * 1e-6, 0, 0);  // x = t in metres
        if (!fix.step(now, truth, Vec3::Zero(), s)) continue;
        ++delivered;
        EXPECT_EQ(now, s.timestamp_us + 100000u) << "delivered at " << now;
        EXPECT_FLOAT_EQ(s.position_m[0], static_cast<float>(s.timestamp_us * 1e-6));
    }
    // Measured at 2 ms, 100 ms, ..., 900 ms (10 fixes); the one of 1 s is still on its way.
    EXPECT_EQ(delivered, 10);
    EXPECT_EQ(fix.pending(), 1u);
    EXPECT_EQ(fix.dropped(), 0u);
}

TEST(SimPositionFixDelay, LongestDelayAtHighestRateLosesNothing) {
    sim::PositionFixConfig c;
    c.rate_hz = 100.0;
    c.delay_s = 0.5;
    sim::Rng rng(1);
    sim::PositionFixModel fix(c, rng);
    hal::PositionFixSample s;
    int delivered = 0;
    uint64_t last = 0;
    for (uint64_t now = 2000; now <= 2000000; now += 2000) {
        if (!fix.step(now, Vec3::Zero(), Vec3::Zero(), s)) continue;
        if (delivered > 1) {
            EXPECT_EQ(s.timestamp_us - last, 10000u);  // after 2 ms, every 10 ms
        }
        last = s.timestamp_us;
        ++delivered;
    }
    EXPECT_EQ(fix.dropped(), 0u);
    EXPECT_EQ(delivered, 151);  // measured at 2 ms, then every 10 ms up to 1.5 s
}

TEST(SimPositionFixDelay, ZeroDelayDeliversAtOnce) {
    sim::PositionFixConfig c;
    c.delay_s = 0.0;
    sim::Rng rng(1);
    sim::PositionFixModel fix(c, rng);
    hal::PositionFixSample s;
    ASSERT_TRUE(fix.step(2000, Vec3::Zero(), Vec3::Zero(), s));
    EXPECT_EQ(s.timestamp_us, 2000u);
    EXPECT_EQ(fix.pending(), 0u);
}

// Through the whole simulation, at the default SIM_POS_DELAY of 0.1 s.
TEST(SimPositionFixDelay, SimulationDeliversFixesOneTenthOfASecondLate) {
    sim::Simulation sim(sim::SimConfig{}, 2);
    EXPECT_DOUBLE_EQ(sim.config().position_fix.delay_s, 0.1);
    int fresh = 0;
    for (int k = 0; k < 1000; ++k) {
        sim.step();
        if (!sim.position_fix().fresh) continue;
        ++fresh;
        EXPECT_EQ(sim.time_us() - sim.position_fix().sample.timestamp_us, 100000u);
    }
    EXPECT_EQ(fresh, 20);  // measured at 2 ms, 100 ms, ..., 1.9 s
}

}  // namespace
