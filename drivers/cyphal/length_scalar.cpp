#include "drivers/cyphal/length_scalar.hpp"

#include "drivers/cyphal/dsdl_codec.hpp"

namespace cyphal {

size_t serialize(const LengthScalar& msg, uint8_t* out, size_t capacity) {
    if (capacity < LengthScalar::kSize) {
        return 0;
    }
    DsdlWriter w(out, capacity);
    w.put_uint(msg.timestamp_us & 0x00FFFFFFFFFFFFFFull, 7);
    w.put_float32(msg.meter);
    return w.size();
}

LengthScalar deserialize_length_scalar(const uint8_t* data, size_t size) {
    DsdlReader r(data, size);
    LengthScalar msg;
    msg.timestamp_us = r.get_uint(7);
    msg.meter = r.get_float32();
    return msg;
}

}  // namespace cyphal
