#pragma once
#include <cstddef>

#include "firmware/core/params.hpp"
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
extern const core::ParamDef kSimCanParams[];
extern const size_t kSimCanParamCount;

// registry must hold kSimCanParams.
FaultPlan fault_plan_from_params(const core::ParamRegistry& registry);

}  // namespace simcan
