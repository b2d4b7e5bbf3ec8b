#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/position_fix.hpp"

namespace cyphal {

// dronecourse.nav.LocalFix.1.0 (definition in dsdl/dronecourse/nav/): a position fix already in
// the local NED frame. No standard type carries position, velocity and their accuracy in one
// transfer small enough for classic CAN at 10 Hz, hence a project type. On the wire it is the
// HAL's sample itself, converted here only (by the driver and by the simulated node alike):
// timestamp uint56 (the measurement time), position and velocity float32, accuracies float16,
// valid a bool padded to a byte.
using LocalFix = hal::PositionFixSample;
constexpr size_t kLocalFixSize = 36;

size_t serialize(const LocalFix& msg, uint8_t* out, size_t capacity);
LocalFix deserialize_local_fix(const uint8_t* data, size_t size);

}  // namespace cyphal
