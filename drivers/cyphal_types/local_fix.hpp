#pragma once
#include <cstddef>
#include <cstdint>

namespace cyphal {

// dronecourse.nav.LocalFix.1.0 (definition in dsdl/dronecourse/nav/): a position fix already in
// the local NED frame. No standard type carries position, velocity and their accuracy in one
// transfer small enough for classic CAN at 10 Hz, hence a project type.
struct LocalFix {
    static constexpr size_t kSize = 36;
    uint64_t timestamp_us = 0;  // uint56
    float position_m[3] = {};
    float velocity_m_s[3] = {};
    float position_std_m = 0.f;    // float16 on the wire
    float velocity_std_m_s = 0.f;  // float16 on the wire
    bool valid = false;            // bool, padded to a byte
};

size_t serialize(const LocalFix& msg, uint8_t* out, size_t capacity);
LocalFix deserialize_local_fix(const uint8_t* data, size_t size);

}  // namespace cyphal
