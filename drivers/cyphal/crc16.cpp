#include "drivers/cyphal/crc16.hpp"

namespace cyphal {

// Bitwise on purpose: a 512-byte table would cost flash for transfers that are a few bytes long.
uint16_t crc16_ccitt_false(const uint8_t* data, size_t size, uint16_t crc) {
    for (size_t i = 0; i < size; ++i) {
        crc = static_cast<uint16_t>(crc ^ (static_cast<uint16_t>(data[i]) << 8));
        for (int bit = 0; bit < 8; ++bit) {
            const bool msb = (crc & 0x8000u) != 0;
            crc = static_cast<uint16_t>(crc << 1);
            if (msb) {
                crc = static_cast<uint16_t>(crc ^ 0x1021u);
            }
        }
    }
    return crc;
}

}  // namespace cyphal
