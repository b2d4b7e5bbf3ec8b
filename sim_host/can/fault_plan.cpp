#include "sim_host/can/fault_plan.hpp"

namespace simcan {

FaultPlan fault_plan(const sim::CanFaultConfig& c) {
    const auto us = [](double s) { return s * 1e6; };
    FaultPlan p;
    p.drop_rate = c.drop_rate;
    p.corrupt_rate = c.corrupt_rate;
    p.undetected_corrupt_rate = c.flip_rate;
    p.babble_start_us = c.babble_start_s < 0.0 ? -1 : static_cast<int64_t>(us(c.babble_start_s));
    p.babble_duration_us = static_cast<uint64_t>(us(c.babble_duration_s));
    p.bus_off_endpoint = c.bus_off_endpoint;
    p.bus_off_at_us = static_cast<int64_t>(us(c.bus_off_at_s));
    p.bus_off_recovery_us = static_cast<uint64_t>(c.bus_off_recovery_ms) * 1000u;
    return p;
}

void FaultPlanRunner::apply(VirtualBus& bus, uint64_t now_us) {
    FaultConfig f;
    f.drop_rate = plan_.drop_rate;
    f.corrupt_rate = plan_.corrupt_rate;
    f.undetected_corrupt_rate = plan_.undetected_corrupt_rate;
    f.babble_id = plan_.babble_id;
    f.babbling = plan_.babble_start_us >= 0 && now_us >= static_cast<uint64_t>(plan_.babble_start_us) &&
                 now_us < static_cast<uint64_t>(plan_.babble_start_us) + plan_.babble_duration_us;
    bus.set_faults(f);
    if (!bus_off_done_ && plan_.bus_off_endpoint >= 0 && plan_.bus_off_at_us >= 0 &&
        now_us >= static_cast<uint64_t>(plan_.bus_off_at_us) &&
        static_cast<size_t>(plan_.bus_off_endpoint) < bus.endpoint_count()) {
        bus.force_bus_off(bus.endpoint(static_cast<size_t>(plan_.bus_off_endpoint)), plan_.bus_off_recovery_us);
        bus_off_done_ = true;
    }
}

}  // namespace simcan
