#pragma once
#include <cstddef>
#include <cstdint>

#include "drivers/cyphal/can_id.hpp"
#include "hal/can_bus.hpp"

namespace cyphal {

// Classic CAN: 8 data bytes a frame, the last of them the tail byte.
constexpr size_t kClassicMtu = 8;
constexpr size_t kPayloadPerFrame = kClassicMtu - 1;
constexpr size_t kCrcSize = 2;

// Frames needed for a payload: one when it fits beside the tail byte, else 7 bytes a frame with
// the two CRC bytes appended after the payload.
constexpr size_t frames_for_payload(size_t payload_size) {
    return payload_size <= kPayloadPerFrame ? 1 : (payload_size + kCrcSize + kPayloadPerFrame - 1) / kPayloadPerFrame;
}

// A received transfer, handed to a subscriber. payload stays valid only during the callback.
struct Transfer {
    uint16_t port_id = 0;
    uint8_t source_node_id = 0;  // kAnonymousSource for anonymous messages
    uint8_t transfer_id = 0;
    Priority priority = Priority::Nominal;
    uint64_t timestamp_us = 0;  // reception time of the first frame
    const uint8_t* payload = nullptr;
    size_t size = 0;
};
constexpr uint8_t kAnonymousSource = 0xFF;

// Splits one transfer into frames. Returns the number of frames written to out (0 when
// max_frames is too small). All frames share can_id; timestamp_us is copied into each.
size_t split_transfer(uint32_t can_id, uint8_t transfer_id, const uint8_t* payload, size_t size,
                      uint64_t timestamp_us, hal::CanFrame* out, size_t max_frames);

}  // namespace cyphal
