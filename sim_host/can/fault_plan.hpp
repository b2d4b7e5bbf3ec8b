#pragma once
#include <cstdint>

#include "sim_host/can/virtual_bus.hpp"
#include "sim_host/world/sim_config.hpp"

namespace simcan {

// Faults of the simulated CAN bus over a run, as the SIM_CAN_* parameters describe them:
// steady per-frame rates plus two timed events, a babbling node and one endpoint going bus-off
// and recovering. apply() is called once per simulation tick, right after advance_to(now_us),
// so a bus-off starts at now_us exactly.
struct FaultPlan {
    double drop_rate = 0.0;
    double corrupt_rate = 0.0;
    double undetected_corrupt_rate = 0.0;
    int64_t babble_start_us = -1;  // < 0: never
    uint64_t babble_duration_us = 0;
    uint32_t babble_id = 0;
    int bus_off_endpoint = -1;  // endpoint index (order of add_endpoint), < 0: none
    int64_t bus_off_at_us = -1;
    uint64_t bus_off_recovery_us = 100000;
};

// The plan the SIM_CAN_* parameters describe.
FaultPlan fault_plan(const sim::CanFaultConfig& config);

class FaultPlanRunner {
public:
    explicit FaultPlanRunner(const FaultPlan& plan) : plan_(plan) {}
    void apply(VirtualBus& bus, uint64_t now_us);
    bool bus_off_done() const { return bus_off_done_; }

private:
    FaultPlan plan_;
    bool bus_off_done_ = false;
};

}  // namespace simcan
