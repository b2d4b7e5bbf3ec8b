#include "sim_host/can/sim_can_params.hpp"

namespace simcan {

using P = SimCanParams;

const core::ParamField<SimCanParams> kSimCanParams[8] = {
    core::param(&P::drop, "SIM_CAN_DROP", 0.f, 0.f, 1.f, "", "CAN frame loss probability on the wire"),
    core::param(&P::corrupt, "SIM_CAN_CORRUPT", 0.f, 0.f, 1.f, "", "CAN frame corruption caught by CAN CRC (retried)"),
    core::param(&P::flip, "SIM_CAN_FLIP", 0.f, 0.f, 1.f, "", "undetected CAN data bit flip probability"),
    core::param(&P::babble_s, "SIM_CAN_BABL_S", -1.f, -1.f, 100000.f, "s", "babbling node starts (<0 never)"),
    core::param(&P::babble_d, "SIM_CAN_BABL_D", 1.f, 0.f, 100000.f, "s", "babbling node duration"),
    core::param(&P::bus_off_ep, "SIM_CAN_BOFF_EP", -1, -1, 15, "", "bus endpoint forced bus-off (<0 none)"),
    core::param(&P::bus_off_s, "SIM_CAN_BOFF_S", 10.f, 0.f, 100000.f, "s", "time of the bus-off"),
    core::param(&P::bus_off_ms, "SIM_CAN_BOFF_MS", 100, 1, 60000, "ms", "bus-off duration before recovery"),
};

FaultPlan SimCanSettings::plan() const {
    const auto us = [](float s) { return static_cast<double>(s) * 1e6; };
    FaultPlan p;
    p.drop_rate = binding_.get(p_.drop);
    p.corrupt_rate = binding_.get(p_.corrupt);
    p.undetected_corrupt_rate = binding_.get(p_.flip);
    const float babble_s = binding_.get(p_.babble_s);
    p.babble_start_us = babble_s < 0.f ? -1 : static_cast<int64_t>(us(babble_s));
    p.babble_duration_us = static_cast<uint64_t>(us(binding_.get(p_.babble_d)));
    p.bus_off_endpoint = binding_.get(p_.bus_off_ep);
    p.bus_off_at_us = static_cast<int64_t>(us(binding_.get(p_.bus_off_s)));
    p.bus_off_recovery_us = static_cast<uint64_t>(binding_.get(p_.bus_off_ms)) * 1000u;
    return p;
}

}  // namespace simcan
