#pragma once
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>

#include "drivers/can_sensors/can_sensor_drivers.hpp"
#include "hal/can_bus.hpp"
#include "sim_host/can/sim_sensor_node.hpp"
#include "sim_host/can/sim_sonar_node.hpp"
#include "sim_host/world/sim_config.hpp"

namespace simcan {

// How the simulator plays a registered CAN sensor (hal/can_sensors.hpp) on the virtual bus, for
// the SITL and the HIL vehicles alike:
//   Node                     the simulated node
//   kOnBusInDirectSitl       whether the direct SITL (no --vehicle-bus) has it on CAN too
//   make(bus, config, sim)   the node, on the IDs the flight controller is configured to hear
//   feed(node, sample, now)  a fresh sample of the sensor's model
// By default the node is SimSensorNode over the driver's wire format, publishing each sample as
// it comes, and the direct SITL hands samples over by a latch, as it does the IMU's.
template <class Sample>
struct SimPeripheral {
    using Wire = typename can_sensors::DriverOf<Sample>::WireFormat;
    using Node = SimSensorNode<Wire>;
    static constexpr bool kOnBusInDirectSitl = false;
    static std::unique_ptr<Node> make(hal::CanBus& bus, const can_sensors::ConfigOf<Sample>& config, const sim::SimConfig&) {
        return std::make_unique<Node>(bus, config);
    }
    static void feed(Node& node, const Sample& sample, uint64_t now_us) { node.publish(sample, now_us); }
};

// The course's CAN sonar: on the bus in every SITL, publishing the latest distance at its own rate.
template <>
struct SimPeripheral<hal::RangeSample> {
    using Node = SimSonarNode;
    static constexpr bool kOnBusInDirectSitl = true;
    static std::unique_ptr<Node> make(hal::CanBus& bus, const sonar::CyphalSonarConfig& config, const sim::SimConfig& sim) {
        SimSonarNodeConfig c;
        c.node_id = config.source_node_id;
        c.subject_id = config.subject_id;
        c.period_us = static_cast<uint64_t>(1e6 / std::max(1.0, sim.sonar.rate_hz));
        return std::make_unique<Node>(bus, c);
    }
    // No echo inside the usable range goes out as NaN: the driver reports it invalid.
    static void feed(Node& node, const hal::RangeSample& s, uint64_t) {
        node.set_distance(s.valid ? s.distance_m : std::numeric_limits<float>::quiet_NaN());
    }
};

}  // namespace simcan
