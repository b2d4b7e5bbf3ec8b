#pragma once
#include <cstddef>
#include <cstdint>

namespace cyphal {

// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor): the transfer CRC
// of multi-frame Cyphal/CAN transfers. Pass the previous result as `crc` to continue a run;
// running it over a payload followed by its big-endian CRC gives 0.
constexpr uint16_t kCrc16Initial = 0xFFFF;
uint16_t crc16_ccitt_false(const uint8_t* data, size_t size, uint16_t crc = kCrc16Initial);

}  // namespace cyphal
