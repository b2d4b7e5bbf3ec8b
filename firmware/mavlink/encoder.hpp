#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/mavlink/frame.hpp"

namespace mavlink {

// Who sends: the vehicle's system and component IDs (parameters) and the link's sequence number,
// which counts every frame sent on the link so a receiver can tell loss.
struct Sender {
    uint8_t sysid = 1;
    uint8_t compid = 1;
    uint8_t seq = 0;
};

// Writes one MAVLink 2 frame of msgid with payload (the message's full length, extensions
// included) into out: trailing zero bytes are cut off as MAVLink 2 asks (at least one payload
// byte stays), the checksum adds the message's CRC_EXTRA, and the sender's sequence number
// advances. Returns the frame's length; 0 (nothing written, sequence unchanged) for a message not
// in the table, a payload longer than it, or an output shorter than the frame.
size_t encode_frame(Sender& sender, uint32_t msgid, const uint8_t* payload, size_t len, uint8_t* out, size_t capacity);

// The payload length after MAVLink 2 truncation of trailing zeros (at least 1).
size_t truncated_length(const uint8_t* payload, size_t len);

}  // namespace mavlink
