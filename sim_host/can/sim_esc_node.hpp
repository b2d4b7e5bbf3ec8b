#pragma once
#include <cstdint>

#include "drivers/cyphal/node.hpp"
#include "drivers/esc/cyphal_motors.hpp"
#include "hal/motors.hpp"
#include "sim_host/world/profiled.hpp"

namespace simcan {

// The four ESCs as one Cyphal node, as a 4-in-1 ESC board would be: takes the UDRAL setpoints
// and readiness, and spins the motors only while readiness says ENGAGED and was heard within the
// timeout (a silent flight controller stops the motors, as on a real vehicle).
class SimEscNode {
public:
    SimEscNode(hal::CanBus& bus, uint8_t node_id, const esc::CyphalMotorsConfig& subjects,
               uint64_t readiness_timeout_us = 500000);

    SIM_PROFILED void service(uint64_t now_us);
    // The command the motors follow now.
    hal::MotorCommand command() const;

    uint32_t setpoints_received() const { return setpoints_; }

private:
    static void on_setpoint(void* context, const cyphal::Transfer& t);
    static void on_readiness(void* context, const cyphal::Transfer& t);

    cyphal::Node node_;
    uint64_t timeout_us_;
    float setpoint_[4] = {};
    bool engaged_ = false;
    uint64_t readiness_us_ = 0;
    uint64_t now_us_ = 0;
    uint32_t setpoints_ = 0;
};

}  // namespace simcan
