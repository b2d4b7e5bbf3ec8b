#pragma once
#include <cstdint>

namespace cyphal {

// The time a sample was measured, for a sample that crossed the bus: the sender's own
// uavcan.time.SynchronizedTimestamp when it gives one, else (0 means unknown) the time the
// transfer arrived. The sender's stamp is taken as it is: the nodes that stamp here (the
// navigation node; in SITL and HIL the simulator, on the flight controller's own clock) share the
// flight controller's time base, and the receiver cannot tell latency from clock offset anyway.
inline uint64_t measurement_time_us(uint64_t stamped_us, uint64_t received_us) {
    return stamped_us != 0 ? stamped_us : received_us;
}

}  // namespace cyphal
