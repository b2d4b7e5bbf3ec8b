#include "drivers/gimbal/gimbal_types.hpp"

#include "drivers/cyphal/dsdl_codec.hpp"

namespace gimbal {

size_t serialize(const Angles& msg, uint8_t* out, size_t capacity) {
    if (capacity < Angles::kSize) {
        return 0;
    }
    cyphal::DsdlWriter w(out, capacity);
    w.put_float32(msg.pitch_rad);
    w.put_float32(msg.yaw_rad);
    return w.size();
}

Angles deserialize_angles(const uint8_t* data, size_t size) {
    cyphal::DsdlReader r(data, size);
    Angles msg;
    msg.pitch_rad = r.get_float32();
    msg.yaw_rad = r.get_float32();
    return msg;
}

}  // namespace gimbal
