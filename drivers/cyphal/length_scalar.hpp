#pragma once
#include <cstddef>
#include <cstdint>

namespace cyphal {

// uavcan.si.sample.length.Scalar.1.0: uavcan.time.SynchronizedTimestamp.1.0 (uint56 microseconds,
// 0 = unknown) then float32 meter. Sealed, 11 bytes, so it always takes a two-frame transfer on
// classic CAN. Definitions in dsdl/uavcan/si/sample/length/ and dsdl/uavcan/time/.
struct LengthScalar {
    static constexpr size_t kSize = 11;
    uint64_t timestamp_us = 0;  // only the low 56 bits are carried
    float meter = 0.f;
};

size_t serialize(const LengthScalar& msg, uint8_t* out, size_t capacity);
LengthScalar deserialize_length_scalar(const uint8_t* data, size_t size);

}  // namespace cyphal
