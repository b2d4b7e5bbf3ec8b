#include "drivers/cyphal_types/vector3_sample.hpp"

#include "drivers/cyphal/dsdl_codec.hpp"

namespace cyphal {

size_t serialize(const Vector3Sample& msg, uint8_t* out, size_t capacity) {
    if (capacity < Vector3Sample::kSize) return 0;
    DsdlWriter w(out, capacity);
    w.put_uint(msg.timestamp_us & 0x00FFFFFFFFFFFFFFull, 7);
    for (float v : msg.value) w.put_float32(v);
    return w.size();
}

Vector3Sample deserialize_vector3_sample(const uint8_t* data, size_t size) {
    DsdlReader r(data, size);
    Vector3Sample msg;
    msg.timestamp_us = r.get_uint(7);
    for (float& v : msg.value) v = r.get_float32();
    return msg;
}

}  // namespace cyphal
