#include "drivers/cyphal/transfer.hpp"

#include "drivers/cyphal/crc16.hpp"

namespace cyphal {

size_t split_transfer(uint32_t can_id, uint8_t transfer_id, const uint8_t* payload, size_t size,
                      uint64_t timestamp_us, hal::CanFrame* out, size_t max_frames) {
    const size_t frame_count = frames_for_payload(size);
    if (frame_count > max_frames) {
        return 0;
    }
    const uint16_t crc = crc16_ccitt_false(payload, size);
    // The bytes to send: payload, then (multi-frame only) the CRC big-endian.
    const size_t total = frame_count == 1 ? size : size + kCrcSize;
    auto byte_at = [&](size_t i) -> uint8_t {
        if (i < size) {
            return payload[i];
        }
        return i == size ? static_cast<uint8_t>(crc >> 8) : static_cast<uint8_t>(crc & 0xFFu);
    };
    size_t offset = 0;
    bool toggle = true;
    for (size_t f = 0; f < frame_count; ++f) {
        hal::CanFrame& frame = out[f];
        frame = hal::CanFrame{};
        frame.id = can_id;
        frame.flags = hal::CanFrame::kExtendedFlag;
        frame.timestamp_us = timestamp_us;
        size_t n = 0;
        while (n < kPayloadPerFrame && offset < total) {
            frame.data[n++] = byte_at(offset++);
        }
        TailByte tail;
        tail.start = f == 0;
        tail.end = f + 1 == frame_count;
        tail.toggle = toggle;
        tail.transfer_id = static_cast<uint8_t>(transfer_id % kTransferIdModulo);
        frame.data[n++] = encode_tail(tail);
        frame.len = static_cast<uint8_t>(n);
        toggle = !toggle;
    }
    return frame_count;
}

}  // namespace cyphal
