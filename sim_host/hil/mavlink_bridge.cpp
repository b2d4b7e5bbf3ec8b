#include "sim_host/hil/mavlink_bridge.hpp"

#include <cstring>

namespace simhil {

size_t wire_bytes(const mavlink::Frame& f, uint8_t* out) {
    size_t n = f.header_len();
    std::memcpy(out, f.header, n);
    std::memcpy(out + n, f.payload, f.wire_len);
    n += f.wire_len;
    out[n++] = static_cast<uint8_t>(f.checksum & 0xFF);
    out[n++] = static_cast<uint8_t>(f.checksum >> 8);
    if (f.is_signed()) {
        std::memcpy(out + n, f.signature, mavlink::kSignatureLen);
        n += mavlink::kSignatureLen;
    }
    return n;
}

void MavlinkBridge::service() {
    uint8_t chunk[512];
    // Board to ground station: one datagram per frame the parser accepts.
    for (;;) {
        const size_t n = board_.read(chunk, sizeof(chunk));
        for (size_t k = 0; k < n; ++k) {
            if (!parser_.push(chunk[k])) continue;
            uint8_t frame[mavlink::kMaxFrame];
            const size_t len = wire_bytes(parser_.frame(), frame);
            ground_.write(frame, len);
            ++counters_.frames_to_ground;
        }
        if (n < sizeof(chunk)) break;
    }
    // Ground station to board: the bytes as they came; datagram boundaries mean nothing on a UART.
    for (;;) {
        const size_t n = ground_.read(chunk, sizeof(chunk));
        if (n == 0) break;
        const size_t written = board_.write(chunk, n);
        counters_.bytes_to_board += written;
        counters_.bytes_lost_to_board += n - written;
    }
}

}  // namespace simhil
