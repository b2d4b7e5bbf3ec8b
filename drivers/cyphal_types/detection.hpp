#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/camera.hpp"

namespace cyphal {

// dronecourse.vision.Detection.1.0 (definition in dsdl/dronecourse/vision/): a camera node's
// detection of the target, in image coordinates, with its noise and the gimbal angles at capture.
// On the wire it is the HAL's detection itself, converted here only: timestamp uint56, pixels and
// distance float32, the three variances float16, the gimbal angles float32.
using Detection = hal::CameraDetection;
constexpr size_t kDetectionSize = 33;

size_t serialize(const Detection& msg, uint8_t* out, size_t capacity);
Detection deserialize_detection(const uint8_t* data, size_t size);

}  // namespace cyphal
