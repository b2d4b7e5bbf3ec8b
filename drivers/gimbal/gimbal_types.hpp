#pragma once
#include <cstddef>
#include <cstdint>

namespace gimbal {

// dronecourse.gimbal.AngularCommand.1.0 and dronecourse.gimbal.Status.1.0 (see dsdl/): the same
// layout, two float32 little-endian, sealed, 8 bytes.
struct Angles {
    static constexpr size_t kSize = 8;
    float pitch_rad = 0.f;
    float yaw_rad = 0.f;
};
using AngularCommand = Angles;
using Status = Angles;

size_t serialize(const Angles& msg, uint8_t* out, size_t capacity);
Angles deserialize_angles(const uint8_t* data, size_t size);

}  // namespace gimbal
