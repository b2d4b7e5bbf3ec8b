#pragma once
#include <memory>

#include "drivers/can_sensors/can_sensor_drivers.hpp"
#include "drivers/cyphal/io_service_group.hpp"
#include "sim_host/can/sim_peripheral.hpp"
#include "sim_host/can/virtual_bus.hpp"
#include "sim_host/hal/latched_inputs.hpp"
#include "sim_host/world/simulation.hpp"

namespace sitl {

// One registered CAN sensor (hal/can_sensors.hpp) in the SITL vehicle: on the bus, its simulated
// node and the flight controller's driver; in the direct SITL (for a sensor not on the bus there)
// the simulator's latch. What the firmware reads is source().
template <class Sample>
class SitlSensor {
public:
    using Peripheral = simcan::SimPeripheral<Sample>;

    // On the bus: the node on its own endpoint (named after the sensor) and the driver on the
    // flight controller's node, serviced with the other drivers.
    void join_bus(simcan::VirtualBus& bus, const char* name, cyphal::Node& fc, const can_sensors::ConfigOf<Sample>& config,
                  const sim::SimConfig& sim) {
        node_ = Peripheral::make(bus.add_endpoint(name), config, sim);
        driver_ = std::make_unique<can_sensors::DriverOf<Sample>>(fc, config);
    }
    template <size_t N>
    void add_driver_to(cyphal::IoServiceGroup<N>& io) {
        if (driver_) io.add(*driver_);
    }

    // A fresh sample of the model, as of the step that ended at now_us.
    void take(const sim::SensorOutput<Sample>& out, uint64_t now_us) {
        if (!out.fresh) return;
        if (node_) {
            Peripheral::feed(*node_, out.sample, now_us);
        } else {
            latch_.push(out.sample);
        }
    }
    void service(uint64_t now_us) {
        if (node_) node_->service(now_us);
    }

    hal::SampleSource<Sample>* source() { return driver_ ? static_cast<hal::SampleSource<Sample>*>(driver_.get()) : &latch_; }

private:
    std::unique_ptr<typename Peripheral::Node> node_;
    std::unique_ptr<can_sensors::DriverOf<Sample>> driver_;
    simhal::SimSource<Sample> latch_;
};

}  // namespace sitl
