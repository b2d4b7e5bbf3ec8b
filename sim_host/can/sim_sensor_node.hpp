#pragma once
#include <cstddef>
#include <cstdint>

#include "drivers/can_sensors/cyphal_sensor.hpp"
#include "drivers/cyphal/node.hpp"
#include "hal/can_bus.hpp"

namespace simcan {

// The simulator as a one-message CAN sensor (a Cyphal node of its own): each sample of the
// sensor's model goes out in the sensor's wire format (can_sensors::CyphalSensor's Wire) with its
// measurement time, plus the node's heartbeat. The battery monitor and the barometer are these.
template <class Wire>
class SimSensorNode {
public:
    using Sample = typename Wire::Sample;

    SimSensorNode(hal::CanBus& bus, const can_sensors::SensorConfig<Wire>& config)
        : node_(bus, cyphal::NodeConfig::with_id(config.source_node_id)) {
        publication_ = node_.advertise(config.subject_id, Wire::kPortName);
    }

    void publish(const Sample& s, uint64_t now_us) {
        uint8_t buf[Wire::kSize];
        if (node_.publish(publication_, buf, Wire::serialize(s, buf, sizeof buf), now_us)) ++published_;
    }
    void service(uint64_t now_us) { node_.service(now_us); }

    uint32_t published() const { return published_; }
    cyphal::Node& node() { return node_; }

private:
    cyphal::Node node_;
    int publication_ = -1;
    uint32_t published_ = 0;
};

}  // namespace simcan
