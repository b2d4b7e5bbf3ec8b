#include "drivers/cyphal_types/source_ts.hpp"

#include "drivers/cyphal/dsdl_codec.hpp"

namespace cyphal {

size_t serialize(const SourceTs& msg, uint8_t* out, size_t capacity) {
    if (capacity < kSourceTsSize) return 0;
    DsdlWriter w(out, capacity);
    w.put_uint(msg.timestamp_us & 0x00FFFFFFFFFFFFFFull, 7);
    w.put_float32(msg.current_a);
    w.put_float32(msg.voltage_v);
    w.put_float32(msg.energy_j);
    w.put_float32(msg.full_energy_j);
    return w.size();
}

SourceTs deserialize_source_ts(const uint8_t* data, size_t size) {
    DsdlReader r(data, size);
    SourceTs msg;
    msg.timestamp_us = r.get_uint(7);
    msg.current_a = r.get_float32();
    msg.voltage_v = r.get_float32();
    msg.energy_j = r.get_float32();
    msg.full_energy_j = r.get_float32();
    return msg;
}

}  // namespace cyphal
