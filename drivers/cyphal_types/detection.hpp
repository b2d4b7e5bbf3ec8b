#pragma once
#include <cstddef>
#include <cstdint>

namespace cyphal {

// dronecourse.vision.Detection.1.0 (definition in dsdl/dronecourse/vision/): a camera node's
// detection of the target, in image coordinates, with its noise and the gimbal angles at capture.
struct Detection {
    static constexpr size_t kSize = 33;
    uint64_t timestamp_us = 0;  // uint56
    float u_px = 0.f;
    float v_px = 0.f;
    float distance_m = 0.f;
    float var_u_px2 = 0.f;        // float16 on the wire
    float var_v_px2 = 0.f;        // float16 on the wire
    float var_distance_m2 = 0.f;  // float16 on the wire
    float gimbal_pitch_rad = 0.f;
    float gimbal_yaw_rad = 0.f;
};

size_t serialize(const Detection& msg, uint8_t* out, size_t capacity);
Detection deserialize_detection(const uint8_t* data, size_t size);

}  // namespace cyphal
