#pragma once
#include <cstddef>
#include <cstdint>

namespace cyphal {

// uavcan.si.sample.angular_velocity.Vector3.1.0 and uavcan.si.sample.acceleration.Vector3.1.0
// share one layout: uavcan.time.SynchronizedTimestamp.1.0 (uint56 microseconds) then float32[3]
// (radian_per_second, or meter_per_second_per_second). Sealed, 19 bytes: a three-frame transfer.
struct Vector3Sample {
    static constexpr size_t kSize = 19;
    uint64_t timestamp_us = 0;
    float value[3] = {};
};

size_t serialize(const Vector3Sample& msg, uint8_t* out, size_t capacity);
Vector3Sample deserialize_vector3_sample(const uint8_t* data, size_t size);

}  // namespace cyphal
