// libFuzzer target: the project's Cyphal message decoders (the camera's detection, the local
// fix, the magnetometer's and IMU's Vector3, the ESC setpoints and readiness, the target
// estimate, the gimbal angles, the sonar's length sample, the heartbeat), any payload. The
// first byte picks the type. Each decoded message, serialized, must decode and serialize to the
// same bytes again: the decoder keeps nothing the encoder cannot write.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "drivers/cyphal/heartbeat.hpp"
#include "drivers/cyphal/length_scalar.hpp"
#include "drivers/cyphal_types/actuator_setpoint.hpp"
#include "drivers/cyphal_types/detection.hpp"
#include "drivers/cyphal_types/local_fix.hpp"
#include "drivers/cyphal_types/target_estimate.hpp"
#include "drivers/cyphal_types/vector3_sample.hpp"
#include "drivers/gimbal/gimbal_types.hpp"

namespace {

// Several messages are hal types (one struct from driver to topic): their encoders live in
// the drivers' namespaces, out of reach of argument-dependent lookup.
using cyphal::serialize;
using gimbal::serialize;

template <class Decode>
void stable(const uint8_t* data, size_t size, Decode decode) {
    uint8_t first[128];
    uint8_t second[128];
    const size_t n1 = serialize(decode(data, size), first, sizeof first);
    const size_t n2 = serialize(decode(first, n1), second, sizeof second);
    if (n1 != n2 || std::memcmp(first, second, n1) != 0) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    const uint8_t* p = data + 1;
    const size_t n = size - 1;
    switch (data[0] % 10) {
        case 0: stable(p, n, cyphal::deserialize_detection); break;
        case 1: stable(p, n, cyphal::deserialize_local_fix); break;
        case 2: stable(p, n, cyphal::deserialize_vector3_sample); break;
        case 3: stable(p, n, cyphal::deserialize_actuator_setpoint4); break;
        case 4: stable(p, n, cyphal::deserialize_readiness); break;
        case 5: stable(p, n, cyphal::deserialize_target_estimate); break;
        case 6: stable(p, n, gimbal::deserialize_angles); break;
        case 7: stable(p, n, cyphal::deserialize_length_scalar); break;
        case 8: stable(p, n, cyphal::deserialize_heartbeat); break;
        default: {
            // Each decoder on a truncated payload: the sealed types zero-extend (the standard's
            // implicit zero extension), never read past the end.
            for (size_t cut = 0; cut <= n && cut < 48; ++cut) {
                (void)cyphal::deserialize_detection(p, cut);
                (void)cyphal::deserialize_local_fix(p, cut);
                (void)cyphal::deserialize_target_estimate(p, cut);
            }
        }
    }
    return 0;
}
