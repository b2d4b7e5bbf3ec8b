#include "firmware/mavlink/crc_x25.hpp"

namespace mavlink {

uint16_t crc_accumulate(const uint8_t* data, size_t len, uint16_t crc) {
    for (size_t k = 0; k < len; ++k) crc = crc_accumulate(data[k], crc);
    return crc;
}

}  // namespace mavlink
