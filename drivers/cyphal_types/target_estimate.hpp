#pragma once
#include <cstddef>
#include <cstdint>

namespace cyphal {

// dronecourse.tracking.TargetEstimate.1.0 (definition in dsdl/dronecourse/tracking/).
struct TargetEstimate {
    static constexpr size_t kSize = 38;
    uint64_t timestamp_us = 0;  // uint56
    float position_m[3] = {};
    float velocity_m_s[3] = {};
    float var_position_m2[3] = {};  // float16 on the wire
    bool valid = false;             // bool, padded to a byte
};

size_t serialize(const TargetEstimate& msg, uint8_t* out, size_t capacity);
TargetEstimate deserialize_target_estimate(const uint8_t* data, size_t size);

}  // namespace cyphal
