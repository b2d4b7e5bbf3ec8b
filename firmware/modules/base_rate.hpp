#pragma once
#include <cstdint>

namespace modules {

// The scheduler's base rate: one tick, the estimator and the control loop. Not a parameter: the
// loops' discretisation (dt = 1 / rate) is fixed at build time, so a rate set at run time would
// change the tick without changing the loops.
constexpr uint16_t kBaseRateHz = 250;

}  // namespace modules
