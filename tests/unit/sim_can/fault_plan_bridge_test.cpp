#include <gtest/gtest.h>

#include <random>

#include "drivers/cyphal/node.hpp"
#include "sim_host/can/can_bridge.hpp"
#include "sim_host/can/fault_plan.hpp"
#include "sim_host/can/virtual_bus.hpp"
#include "sim_host/world/sim_params.hpp"

namespace {
std::function<double()> bus_uniform_from(std::mt19937_64& g) {
    return [&g] { return std::uniform_real_distribution<double>(0.0, 1.0)(g); };
}
}  // namespace

TEST(SimCanParams, SimParametersDescribeThePlan) {
    // The SIM_CAN_* names are simulator parameters (--set, --params), off by default.
    sim::SimConfig c;
    EXPECT_FALSE(c.can.any());
    const simcan::FaultPlan defaults = simcan::fault_plan(c.can);
    EXPECT_EQ(defaults.drop_rate, 0.0);
    EXPECT_LT(defaults.babble_start_us, 0);
    EXPECT_LT(defaults.bus_off_endpoint, 0);
    ASSERT_EQ(sim::set_sim_param(c, "SIM_CAN_DROP", 0.25), sim::SimParamResult::Ok);
    ASSERT_EQ(sim::set_sim_param(c, "SIM_CAN_BABL_S", 0.5), sim::SimParamResult::Ok);
    ASSERT_EQ(sim::set_sim_param(c, "SIM_CAN_BABL_D", 0.2), sim::SimParamResult::Ok);
    ASSERT_EQ(sim::set_sim_param(c, "SIM_CAN_BOFF_EP", 1), sim::SimParamResult::Ok);
    ASSERT_EQ(sim::set_sim_param(c, "SIM_CAN_BOFF_S", 1), sim::SimParamResult::Ok);
    ASSERT_EQ(sim::set_sim_param(c, "SIM_CAN_BOFF_MS", 50), sim::SimParamResult::Ok);
    // Refused with the table's ranges, nothing changed.
    EXPECT_EQ(sim::set_sim_param(c, "SIM_CAN_DROP", 1.5), sim::SimParamResult::OutOfRange);
    EXPECT_EQ(sim::set_sim_param(c, "SIM_CAN_BOFF_MS", 2.5), sim::SimParamResult::NotAnInteger);
    EXPECT_TRUE(c.can.any());
    const simcan::FaultPlan p = simcan::fault_plan(c.can);
    EXPECT_DOUBLE_EQ(p.drop_rate, 0.25);
    EXPECT_EQ(p.babble_start_us, 500000);
    EXPECT_EQ(p.babble_duration_us, 200000u);
    EXPECT_EQ(p.bus_off_endpoint, 1);
    EXPECT_EQ(p.bus_off_at_us, 1000000);
    EXPECT_EQ(p.bus_off_recovery_us, 50000u);

    std::mt19937_64 g(1);
    simcan::VirtualBus bus(bus_uniform_from(g));
    bus.add_endpoint("fc");
    auto& sonar = bus.add_endpoint("sonar");
    simcan::FaultPlanRunner runner(p);
    bool babbled_early = false, babbled_in_window = false, babbled_late = false;
    uint64_t bus_off_from = 0, bus_off_to = 0;
    for (uint64_t t = 0; t <= 2000000; t += 1000) {
        bus.advance_to(t);
        runner.apply(bus, t);
        if (bus.faults().babbling) {
            (t < 500000 ? babbled_early : t < 700000 ? babbled_in_window
                                                     : babbled_late) = true;
        }
        if (sonar.counters().bus_off && bus_off_from == 0) bus_off_from = t;
        if (!sonar.counters().bus_off && bus_off_from != 0 && bus_off_to == 0) bus_off_to = t;
    }
    EXPECT_FALSE(babbled_early);
    EXPECT_TRUE(babbled_in_window);
    EXPECT_FALSE(babbled_late);
    EXPECT_EQ(bus_off_from, 1000000u);
    EXPECT_EQ(bus_off_to, 1050000u);
    EXPECT_EQ(sonar.counters().bus_off_events, 1u);
}

TEST(CanBridge, JoinsTwoBusesSoNodesSeeEachOther) {
    std::mt19937_64 g1(1), g2(2);
    simcan::VirtualBus sim(bus_uniform_from(g1)), real(bus_uniform_from(g2));
    auto& sim_node_ep = sim.add_endpoint("fc");
    auto& sim_bridge_ep = sim.add_endpoint("bridge");
    auto& real_bridge_ep = real.add_endpoint("bridge");
    auto& real_node_ep = real.add_endpoint("tool");
    simcan::CanBridge bridge(sim_bridge_ep, real_bridge_ep);
    cyphal::NodeConfig c1;
    c1.node_id = 1;
    cyphal::NodeConfig c2;
    c2.node_id = 99;
    cyphal::Node a(sim_node_ep, c1), b(real_node_ep, c2);
    for (uint64_t t = 0; t <= 2000000; t += 1000) {
        sim.advance_to(t);
        real.advance_to(t);
        bridge.pump();
        a.service(t);
        b.service(t);
    }
    hal::CanNodeInfo info;
    ASSERT_TRUE(a.find_node(99, info));
    EXPECT_TRUE(info.online);
    // Heartbeats queued at t go on the wire at the next tick: the 2 s ones have not crossed yet.
    EXPECT_EQ(info.uptime_s, 1u);
    ASSERT_TRUE(b.find_node(1, info));
    EXPECT_TRUE(info.online);
    EXPECT_EQ(bridge.forwarded_a_to_b(), 2u);  // heartbeats of 0 and 1 s
    EXPECT_EQ(bridge.forwarded_b_to_a(), 2u);
    EXPECT_EQ(bridge.dropped(), 0u);
}
