#include "drivers/cyphal_types/actuator_setpoint.hpp"

#include "drivers/cyphal/dsdl_codec.hpp"
#include "drivers/cyphal_types/float16.hpp"

namespace cyphal {

size_t serialize(const ActuatorSetpoint4& msg, uint8_t* out, size_t capacity) {
    if (capacity < ActuatorSetpoint4::kSize) return 0;
    DsdlWriter w(out, capacity);
    for (float v : msg.value) w.put_uint(float16_from_float(v), 2);
    return w.size();
}

ActuatorSetpoint4 deserialize_actuator_setpoint4(const uint8_t* data, size_t size) {
    DsdlReader r(data, size);
    ActuatorSetpoint4 msg;
    for (float& v : msg.value) v = float_from_float16(static_cast<uint16_t>(r.get_uint(2)));
    return msg;
}

size_t serialize(Readiness readiness, uint8_t* out, size_t capacity) {
    if (capacity < 1) return 0;
    out[0] = static_cast<uint8_t>(readiness) & 0x03u;
    return 1;
}

Readiness deserialize_readiness(const uint8_t* data, size_t size) {
    DsdlReader r(data, size);
    switch (r.get_uint(1) & 0x03u) {
        case 3: return Readiness::Engaged;
        case 2: return Readiness::Standby;
        default: return Readiness::Sleep;  // 1 is reserved: treated as the safe state
    }
}

}  // namespace cyphal
