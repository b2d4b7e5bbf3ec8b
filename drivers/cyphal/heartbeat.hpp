#pragma once
#include <cstddef>
#include <cstdint>

namespace cyphal {

// uavcan.node.Heartbeat.1.0 (definition in dsdl/uavcan/node/7509.Heartbeat.1.0.dsdl).
enum class Health : uint8_t { Nominal = 0,
                              Advisory = 1,
                              Caution = 2,
                              Warning = 3 };
enum class Mode : uint8_t { Operational = 0,
                            Initialization = 1,
                            Maintenance = 2,
                            SoftwareUpdate = 3 };

struct Heartbeat {
    static constexpr uint16_t kFixedSubjectId = 7509;
    static constexpr size_t kSize = 7;
    static constexpr size_t kExtent = 12;  // @extent 12*8 bits: what a receiver must accept

    uint32_t uptime_s = 0;
    Health health = Health::Nominal;
    Mode mode = Mode::Operational;
    uint8_t vendor_specific_status_code = 0;
};

// Writes kSize bytes; returns the number written (0 when capacity is too small).
size_t serialize(const Heartbeat& msg, uint8_t* out, size_t capacity);
// Never fails: missing bytes read as zero, extra bytes are ignored (DSDL extensibility rules).
Heartbeat deserialize_heartbeat(const uint8_t* data, size_t size);

const char* health_name(Health health);
const char* mode_name(Mode mode);

}  // namespace cyphal
