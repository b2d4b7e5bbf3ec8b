#pragma once
#include <random>

#include "drivers/cyphal/node.hpp"
#include "sim_host/can/virtual_bus.hpp"

// Two Cyphal nodes on one fault-free virtual bus, advanced together in 1 ms steps.
struct TwoNodes {
    std::mt19937_64 rng{1};
    simcan::VirtualBus bus{[this] { return std::uniform_real_distribution<double>(0, 1)(rng); }};
    simcan::VirtualBus::Endpoint& a_port = bus.add_endpoint("a");
    simcan::VirtualBus::Endpoint& b_port = bus.add_endpoint("b");
    cyphal::Node a{a_port, cyphal::NodeConfig::with_id(1)};
    cyphal::Node b{b_port, cyphal::NodeConfig::with_id(22)};
    uint64_t now = 0;

    // Lets the wire carry everything queued, then both nodes handle what arrived.
    void run_ms(int ms) {
        for (int k = 0; k < ms; ++k) {
            now += 1000;
            a.service(now);
            b.service(now);
            bus.advance_to(now);
            a.service(now);
            b.service(now);
        }
    }
};
