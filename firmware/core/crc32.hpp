#pragma once
#include <cstddef>
#include <cstdint>

namespace core {

// CRC-32 (IEEE 802.3, reflected, init and final xor 0xFFFFFFFF): "123456789" gives 0xCBF43926.
uint32_t crc32(const uint8_t* data, size_t len, uint32_t crc = 0);

}  // namespace core
