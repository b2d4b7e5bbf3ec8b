#pragma once
#include <cstdint>

#include "drivers/cyphal/node.hpp"
#include "hal/can_bus.hpp"
#include "sim_host/world/profiled.hpp"

namespace simcan {

struct SimSonarNodeConfig {
    uint8_t node_id = 20;        // CAN_SONAR_NODE
    uint16_t subject_id = 1100;  // CAN_SONAR_SUBJ
    uint64_t period_us = 50000;  // 20 Hz, the sonar's rate
};

// The CAN sonar of the SITL: a Cyphal node of its own on a bus endpoint. The simulator sets the
// distance it measures each tick; service() publishes uavcan.si.sample.length.Scalar.1.0 at the
// sonar's rate and the node's heartbeat at 1 Hz. set_silent(true) models a dead sensor.
class SimSonarNode {
public:
    SimSonarNode(hal::CanBus& bus, const SimSonarNodeConfig& config);
    void set_distance(float meter) { distance_m_ = meter; }
    void set_silent(bool silent) { silent_ = silent; }
    SIM_PROFILED void service(uint64_t now_us);
    uint32_t published() const { return published_; }
    cyphal::Node& node() { return node_; }

private:
    SimSonarNodeConfig config_;
    cyphal::Node node_;
    int publication_ = -1;
    float distance_m_ = 0.f;
    bool silent_ = false;
    bool started_ = false;
    uint64_t next_us_ = 0;
    uint32_t published_ = 0;
};

}  // namespace simcan
