#include "boards/common/uart_transmit.hpp"

namespace boards {

size_t queue_transmit(ByteRing& ring, UartMode mode, const uint8_t* src, size_t len) {
    if (mode == UartMode::Frames) {
        // Only the producer (this caller) fills the ring, so the room seen here cannot shrink.
        if (len > ring.free()) return 0;
        for (size_t k = 0; k < len; ++k) ring.push(src[k]);
        return len;
    }
    size_t consumed = 0;
    while (consumed < len) {
        const uint8_t c = src[consumed];
        if (c == '\n' && mode == UartMode::Console) {
            // Both bytes or neither, so a retry never sends a lone CR twice.
            if (ring.free() < 2) break;
            ring.push('\r');
            ring.push('\n');
        } else if (!ring.push(c)) {
            break;
        }
        ++consumed;
    }
    return consumed;
}

}  // namespace boards
