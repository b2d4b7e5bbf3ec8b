#include "drivers/cyphal_types/target_estimate.hpp"

#include "drivers/cyphal/dsdl_codec.hpp"
#include "drivers/cyphal_types/float16.hpp"

namespace cyphal {

size_t serialize(const TargetEstimate& msg, uint8_t* out, size_t capacity) {
    if (capacity < TargetEstimate::kSize) return 0;
    DsdlWriter w(out, capacity);
    w.put_uint(msg.timestamp_us & 0x00FFFFFFFFFFFFFFull, 7);
    for (float v : msg.position_m) w.put_float32(v);
    for (float v : msg.velocity_m_s) w.put_float32(v);
    for (float v : msg.var_position_m2) w.put_uint(float16_from_float(v), 2);
    w.put_uint(msg.valid ? 1 : 0, 1);
    return w.size();
}

TargetEstimate deserialize_target_estimate(const uint8_t* data, size_t size) {
    DsdlReader r(data, size);
    TargetEstimate msg;
    msg.timestamp_us = r.get_uint(7);
    for (float& v : msg.position_m) v = r.get_float32();
    for (float& v : msg.velocity_m_s) v = r.get_float32();
    for (float& v : msg.var_position_m2) v = float_from_float16(static_cast<uint16_t>(r.get_uint(2)));
    msg.valid = (r.get_uint(1) & 1u) != 0;  // a truncated transfer reads as not valid
    return msg;
}

}  // namespace cyphal
