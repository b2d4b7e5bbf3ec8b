#pragma once
#include <cstddef>
#include <cstdint>

namespace mavlink {

// CRC-16/MCRF4XX (poly 0x1021 reflected, init 0xFFFF, no final xor), the "X.25" checksum of the
// MAVLink specification. A frame's checksum covers the header after the start byte, the payload
// and then the message's CRC_EXTRA byte, which ties the checksum to the message's field layout.
constexpr uint16_t kCrcInit = 0xFFFF;

inline uint16_t crc_accumulate(uint8_t byte, uint16_t crc) {
    uint8_t tmp = static_cast<uint8_t>(byte ^ static_cast<uint8_t>(crc & 0xFF));
    tmp = static_cast<uint8_t>(tmp ^ static_cast<uint8_t>(tmp << 4));
    return static_cast<uint16_t>((crc >> 8) ^ (static_cast<uint16_t>(tmp) << 8) ^ (static_cast<uint16_t>(tmp) << 3) ^
                                 (tmp >> 4));
}

uint16_t crc_accumulate(const uint8_t* data, size_t len, uint16_t crc);

}  // namespace mavlink
