#include "sim_host/can/fault_plan.hpp"

namespace simcan {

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
