#include "sim_host/can/sim_can_params.hpp"

namespace simcan {

using core::ParamDef;
using core::ParamType;

const ParamDef kSimCanParams[] = {
    {"SIM_CAN_DROP", ParamType::Float, 0.f, 0.f, 1.f, "", "CAN frame loss probability on the wire"},
    {"SIM_CAN_CORRUPT", ParamType::Float, 0.f, 0.f, 1.f, "", "CAN frame corruption caught by CAN CRC (retried)"},
    {"SIM_CAN_FLIP", ParamType::Float, 0.f, 0.f, 1.f, "", "undetected CAN data bit flip probability"},
    {"SIM_CAN_BABL_S", ParamType::Float, -1.f, -1.f, 100000.f, "s", "babbling node starts (<0 never)"},
    {"SIM_CAN_BABL_D", ParamType::Float, 1.f, 0.f, 100000.f, "s", "babbling node duration"},
    {"SIM_CAN_BOFF_EP", ParamType::Int32, -1, -1, 15, "", "bus endpoint forced bus-off (<0 none)"},
    {"SIM_CAN_BOFF_S", ParamType::Float, 10.f, 0.f, 100000.f, "s", "time of the bus-off"},
    {"SIM_CAN_BOFF_MS", ParamType::Int32, 100, 1, 60000, "ms", "bus-off duration before recovery"},
};
const size_t kSimCanParamCount = sizeof kSimCanParams / sizeof kSimCanParams[0];

FaultPlan fault_plan_from_params(const core::ParamRegistry& r) {
    FaultPlan p;
    p.drop_rate = r.get_float(r.find("SIM_CAN_DROP"));
    p.corrupt_rate = r.get_float(r.find("SIM_CAN_CORRUPT"));
    p.undetected_corrupt_rate = r.get_float(r.find("SIM_CAN_FLIP"));
    const float babble_s = r.get_float(r.find("SIM_CAN_BABL_S"));
    p.babble_start_us = babble_s < 0.f ? -1 : static_cast<int64_t>(static_cast<double>(babble_s) * 1e6);
    p.babble_duration_us = static_cast<uint64_t>(static_cast<double>(r.get_float(r.find("SIM_CAN_BABL_D"))) * 1e6);
    p.bus_off_endpoint = r.get_int(r.find("SIM_CAN_BOFF_EP"));
    p.bus_off_at_us = static_cast<int64_t>(static_cast<double>(r.get_float(r.find("SIM_CAN_BOFF_S"))) * 1e6);
    p.bus_off_recovery_us = static_cast<uint64_t>(r.get_int(r.find("SIM_CAN_BOFF_MS"))) * 1000u;
    return p;
}

}  // namespace simcan
