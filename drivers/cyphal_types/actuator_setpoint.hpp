#pragma once
#include <cstddef>
#include <cstdint>

namespace cyphal {

// reg.udral.service.actuator.common.sp.Vector4.0.1: float16[4] normalised setpoints (0..1 for
// an ESC's thrust demand), 8 bytes: a two-frame transfer.
struct ActuatorSetpoint4 {
    static constexpr size_t kSize = 8;
    float value[4] = {};
};

// reg.udral.service.common.Readiness.0.1: uint2 (SLEEP 0, STANDBY 2, ENGAGED 3), 1 byte. An ESC
// spins only while ENGAGED and stops when readiness goes silent.
enum class Readiness : uint8_t { Sleep = 0,
                                 Standby = 2,
                                 Engaged = 3 };

size_t serialize(const ActuatorSetpoint4& msg, uint8_t* out, size_t capacity);
ActuatorSetpoint4 deserialize_actuator_setpoint4(const uint8_t* data, size_t size);
size_t serialize(Readiness readiness, uint8_t* out, size_t capacity);
Readiness deserialize_readiness(const uint8_t* data, size_t size);

}  // namespace cyphal
