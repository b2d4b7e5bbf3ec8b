#include "drivers/cyphal/heartbeat.hpp"

#include "drivers/cyphal/dsdl_codec.hpp"

namespace cyphal {

size_t serialize(const Heartbeat& msg, uint8_t* out, size_t capacity) {
    if (capacity < Heartbeat::kSize) {
        return 0;
    }
    DsdlWriter w(out, capacity);
    w.put_uint(msg.uptime_s, 4);
    // Health (uint2) and Mode (uint3) are nested composites, so each is padded to a whole byte.
    w.put_uint(static_cast<uint8_t>(msg.health) & 0x3u, 1);
    w.put_uint(static_cast<uint8_t>(msg.mode) & 0x7u, 1);
    w.put_uint(msg.vendor_specific_status_code, 1);
    return w.size();
}

Heartbeat deserialize_heartbeat(const uint8_t* data, size_t size) {
    DsdlReader r(data, size);
    Heartbeat msg;
    msg.uptime_s = static_cast<uint32_t>(r.get_uint(4));
    msg.health = static_cast<Health>(r.get_uint(1) & 0x3u);
    // Mode is uint3: values 4..7 are not defined yet but must still be carried, not rejected.
    msg.mode = static_cast<Mode>(r.get_uint(1) & 0x7u);
    msg.vendor_specific_status_code = static_cast<uint8_t>(r.get_uint(1));
    return msg;
}

const char* health_name(Health health) {
    switch (health) {
        case Health::Nominal: return "NOMINAL";
        case Health::Advisory: return "ADVISORY";
        case Health::Caution: return "CAUTION";
        case Health::Warning: return "WARNING";
    }
    return "?";
}

const char* mode_name(Mode mode) {
    switch (mode) {
        case Mode::Operational: return "OPERATIONAL";
        case Mode::Initialization: return "INITIALIZATION";
        case Mode::Maintenance: return "MAINTENANCE";
        case Mode::SoftwareUpdate: return "SOFTWARE_UPDATE";
    }
    return "RESERVED";
}

}  // namespace cyphal
