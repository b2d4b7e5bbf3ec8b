#include "drivers/cyphal_types/local_fix.hpp"

#include "drivers/cyphal/dsdl_codec.hpp"
#include "drivers/cyphal_types/float16.hpp"

namespace cyphal {

size_t serialize(const LocalFix& msg, uint8_t* out, size_t capacity) {
    if (capacity < kLocalFixSize) return 0;
    DsdlWriter w(out, capacity);
    w.put_uint(msg.timestamp_us & 0x00FFFFFFFFFFFFFFull, 7);
    for (float v : msg.position_m) w.put_float32(v);
    for (float v : msg.velocity_m_s) w.put_float32(v);
    w.put_uint(float16_from_float(msg.position_std_m), 2);
    w.put_uint(float16_from_float(msg.velocity_std_m_s), 2);
    w.put_uint(msg.valid ? 1 : 0, 1);
    return w.size();
}

LocalFix deserialize_local_fix(const uint8_t* data, size_t size) {
    DsdlReader r(data, size);
    LocalFix msg;
    msg.timestamp_us = r.get_uint(7);
    for (float& v : msg.position_m) v = r.get_float32();
    for (float& v : msg.velocity_m_s) v = r.get_float32();
    msg.position_std_m = float_from_float16(static_cast<uint16_t>(r.get_uint(2)));
    msg.velocity_std_m_s = float_from_float16(static_cast<uint16_t>(r.get_uint(2)));
    msg.valid = (r.get_uint(1) & 1u) != 0;
    return msg;
}

}  // namespace cyphal
