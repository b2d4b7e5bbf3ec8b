#include "drivers/cyphal/crc16.hpp"

#include <array>

namespace cyphal {

namespace {

// The CRC of a 4-bit value shifted through the register: a 16-entry table (32 bytes of flash)
// takes a byte in two steps instead of eight. A 256-entry table would take one, for 512 bytes
// spent on transfers of a few bytes each.
constexpr std::array<uint16_t, 16> nibble_table() {
    std::array<uint16_t, 16> t{};
    for (uint16_t n = 0; n < 16; ++n) {
        uint16_t crc = static_cast<uint16_t>(n << 12);
        for (int bit = 0; bit < 4; ++bit)
            crc = static_cast<uint16_t>((crc & 0x8000u) != 0 ? (crc << 1) ^ 0x1021u : crc << 1);
        t[n] = crc;
    }
    return t;
}
constexpr std::array<uint16_t, 16> kNibble = nibble_table();

inline uint16_t step(uint16_t crc, uint8_t nibble) {
    return static_cast<uint16_t>((crc << 4) ^ kNibble[((crc >> 12) ^ nibble) & 0x0Fu]);
}

}  // namespace

uint16_t crc16_ccitt_false(const uint8_t* data, size_t size, uint16_t crc) {
    for (size_t i = 0; i < size; ++i) {
        crc = step(crc, static_cast<uint8_t>(data[i] >> 4));
        crc = step(crc, static_cast<uint8_t>(data[i] & 0x0Fu));
    }
    return crc;
}

}  // namespace cyphal
