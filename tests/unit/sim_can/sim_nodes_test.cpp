#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "drivers/cyphal/io_service_group.hpp"
#include "drivers/cyphal/node.hpp"
#include "drivers/gimbal/cyphal_gimbal.hpp"
#include "drivers/sonar/cyphal_sonar.hpp"
#include "sim_host/can/sim_gimbal_node.hpp"
#include "sim_host/can/sim_sonar_node.hpp"
#include "sim_host/can/virtual_bus.hpp"

// The flight controller's drivers against the simulated peripherals, over the virtual bus: the
// wiring the SITL uses.
namespace {
struct Network {
    std::mt19937_64 g{5};
    simcan::VirtualBus bus{[this] { return std::uniform_real_distribution<double>(0.0, 1.0)(g); }};
    simcan::VirtualBus::Endpoint& fc_ep = bus.add_endpoint("fc");
    simcan::VirtualBus::Endpoint& sonar_ep = bus.add_endpoint("sonar");
    simcan::VirtualBus::Endpoint& gimbal_ep = bus.add_endpoint("gimbal");
    cyphal::Node fc{fc_ep, cyphal::NodeConfig{}};
    sonar::CyphalSonar sonar{fc, sonar::CyphalSonarConfig{}};
    gimbal::CyphalGimbal gimbal{fc, gimbal::CyphalGimbalConfig{}};
    cyphal::IoServiceGroup<3> io;
    simcan::SimSonarNode sim_sonar{sonar_ep, simcan::SimSonarNodeConfig{}};
    simcan::SimGimbalNode sim_gimbal{gimbal_ep, simcan::SimGimbalNodeConfig{}};
    uint64_t t = 0;
    Network() {
        io.add(fc);
        io.add(sonar);
        io.add(gimbal);
    }
    void tick() {  // 4 ms, as a 250 Hz I/O task
        t += 4000;
        bus.advance_to(t);
        sim_sonar.service(t);
        sim_gimbal.service(t);
        io.service(t);
    }
};
}  // namespace

TEST(SimCanNodes, SonarRangeReachesDriverAndGoesStaleWhenSilent) {
    Network n;
    hal::RangeSample s;
    int updates = 0;
    for (int i = 0; i < 250; ++i) {  // 1 s
        n.sim_sonar.set_distance(1.0f + 0.001f * static_cast<float>(i));
        n.tick();
        if (n.sonar.read(s)) ++updates;
    }
    EXPECT_EQ(n.sim_sonar.published(), 20u);  // 20 Hz
    EXPECT_EQ(updates, 20);
    EXPECT_TRUE(s.valid);
    // Publications are due every 50 ms from t = 4 ms and go out at the first 4 ms tick at or
    // after that: the last is due at 954 ms, sent at 956 ms, which is tick i = 238.
    EXPECT_NEAR(s.distance_m, 1.0f + 0.001f * 238, 1e-5f);
    // Heartbeats put the peripherals in the node table.
    hal::CanNodeInfo info;
    ASSERT_TRUE(n.fc.find_node(20, info));
    EXPECT_TRUE(info.online);
    ASSERT_TRUE(n.fc.find_node(21, info));
    EXPECT_TRUE(info.online);
    n.sim_sonar.set_silent(true);
    for (int i = 0; i < 60; ++i) n.tick();  // 240 ms > 200 ms timeout
    n.sonar.read(s);
    EXPECT_FALSE(s.valid);
    for (int i = 0; i < 750; ++i) n.tick();  // 3 s more: lost from the table
    ASSERT_TRUE(n.fc.find_node(20, info));
    EXPECT_FALSE(info.online);
    EXPECT_EQ(n.fc.errors().abandoned_transfers(), 0u);
}

TEST(SimCanNodes, GimbalCommandReachesNodeAndStatusComesBack) {
    Network n;
    n.gimbal.command(-0.7f, 0.2f);
    n.sim_gimbal.set_status(-0.6f, 0.15f);
    for (int i = 0; i < 250; ++i) n.tick();
    ASSERT_TRUE(n.sim_gimbal.has_command());
    EXPECT_FLOAT_EQ(n.sim_gimbal.last_command().pitch_rad, -0.7f);
    EXPECT_FLOAT_EQ(n.sim_gimbal.last_command().yaw_rad, 0.2f);
    EXPECT_EQ(n.sim_gimbal.commands_received(), 50u);
    hal::GimbalStatus s = n.gimbal.status();
    EXPECT_TRUE(s.online);
    EXPECT_FLOAT_EQ(s.pitch_rad, -0.6f);
    EXPECT_FLOAT_EQ(s.yaw_rad, 0.15f);
    n.sim_gimbal.set_silent(true);
    for (int i = 0; i < 130; ++i) n.tick();  // 520 ms > 500 ms
    EXPECT_FALSE(n.gimbal.status().online);
    n.sim_gimbal.set_silent(false);
    for (int i = 0; i < 10; ++i) n.tick();
    EXPECT_TRUE(n.gimbal.status().online);
    // About 6 % of the wire: heartbeats, 20 Hz range, 2 x 50 Hz gimbal traffic.
    EXPECT_GT(n.bus.stats().load, 0.01);
    EXPECT_LT(n.bus.stats().load, 0.1);
}
