#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/battery.hpp"

namespace cyphal {

// reg.udral.physics.electricity.SourceTs.0.1, the energy source a UDRAL battery publishes:
// uavcan.time.SynchronizedTimestamp.1.0 (uint56 microseconds), then Source.0.1: Power.0.1
// (current, ampere; voltage, volt) and energy, full_energy (joule), each a float32. Sealed, 23
// bytes: a four-frame transfer on classic CAN. Its fields are hal::BatterySample's, in SI units
// both: the wire type is the sample.
using SourceTs = hal::BatterySample;
constexpr size_t kSourceTsSize = 23;

size_t serialize(const SourceTs& msg, uint8_t* out, size_t capacity);
SourceTs deserialize_source_ts(const uint8_t* data, size_t size);

}  // namespace cyphal
