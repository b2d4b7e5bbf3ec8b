#pragma once
#include <cstddef>

#include "firmware/core/param_set.hpp"
#include "sim_host/can/fault_plan.hpp"

namespace simcan {

// Simulator parameters of the virtual CAN bus (all faults off by default):
//   SIM_CAN_DROP     0     probability a frame vanishes on the wire
//   SIM_CAN_CORRUPT  0     probability a frame is hit and caught by the CAN CRC (error frame, retry)
//   SIM_CAN_FLIP     0     probability a data bit flips undetected (exercises the transfer CRC)
//   SIM_CAN_BABL_S   -1    time a babbling node starts, s (< 0: never)
//   SIM_CAN_BABL_D   1     how long it babbles, s
//   SIM_CAN_BOFF_EP  -1    endpoint that goes bus-off (0 flight controller, 1 sonar, 2 gimbal in the SITL)
//   SIM_CAN_BOFF_S   10    when it goes bus-off, s
//   SIM_CAN_BOFF_MS  100   how long it stays bus-off, ms
struct SimCanParams {
    core::FloatParam drop, corrupt, flip, babble_s, babble_d, bus_off_s;
    core::IntParam bus_off_ep, bus_off_ms;
};

extern const core::ParamField<SimCanParams> kSimCanParams[8];

// The table bound to a registry, and the fault plan it describes.
class SimCanSettings {
public:
    bool add(core::ParamRegistry& registry) { return binding_.add(registry, kSimCanParams, p_); }
    FaultPlan plan() const;

private:
    core::ParamBinding binding_;
    SimCanParams p_;
};

}  // namespace simcan
