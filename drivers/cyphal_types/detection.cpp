#include "drivers/cyphal_types/detection.hpp"

#include "drivers/cyphal/dsdl_codec.hpp"
#include "drivers/cyphal_types/float16.hpp"

namespace cyphal {

size_t serialize(const Detection& msg, uint8_t* out, size_t capacity) {
    if (capacity < kDetectionSize) return 0;
    DsdlWriter w(out, capacity);
    w.put_uint(msg.timestamp_us & 0x00FFFFFFFFFFFFFFull, 7);
    w.put_float32(msg.u_px);
    w.put_float32(msg.v_px);
    w.put_float32(msg.distance_m);
    w.put_uint(float16_from_float(msg.var_u_px2), 2);
    w.put_uint(float16_from_float(msg.var_v_px2), 2);
    w.put_uint(float16_from_float(msg.var_distance_m2), 2);
    w.put_float32(msg.gimbal_pitch_rad);
    w.put_float32(msg.gimbal_yaw_rad);
    return w.size();
}

Detection deserialize_detection(const uint8_t* data, size_t size) {
    DsdlReader r(data, size);
    Detection msg;
    msg.timestamp_us = r.get_uint(7);
    msg.u_px = r.get_float32();
    msg.v_px = r.get_float32();
    msg.distance_m = r.get_float32();
    msg.var_u_px2 = float_from_float16(static_cast<uint16_t>(r.get_uint(2)));
    msg.var_v_px2 = float_from_float16(static_cast<uint16_t>(r.get_uint(2)));
    msg.var_distance_m2 = float_from_float16(static_cast<uint16_t>(r.get_uint(2)));
    msg.gimbal_pitch_rad = r.get_float32();
    msg.gimbal_yaw_rad = r.get_float32();
    return msg;
}

}  // namespace cyphal
