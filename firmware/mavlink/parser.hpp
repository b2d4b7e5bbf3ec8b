#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/mavlink/frame.hpp"

namespace mavlink {

// What the parser dropped, and why. A frame is counted once, under the first reason found.
struct ParserCounters {
    uint32_t frames = 0;         // accepted (checksum good)
    uint32_t v1_frames = 0;      // of which MAVLink 1
    uint32_t signed_frames = 0;  // of which carrying a signature (checked by the link, not here)
    uint32_t bad_crc = 0;
    uint32_t unknown_msg = 0;  // not in the message table: no CRC_EXTRA to check it with
    uint32_t truncated = 0;    // a v1 payload shorter than the message, or cut off by the datagram's end
    uint32_t overlong = 0;     // a payload longer than the message with all its extensions
    uint32_t bad_flags = 0;    // incompatibility flags this parser does not know: framing unknown
    uint32_t noise_bytes = 0;  // bytes outside any frame
};

// A byte-at-a-time MAVLink 2 parser with MAVLink 1 fallback. It buffers at most the longest
// payload of the message table: a longer or unknown frame is skipped by its declared length, so
// the stream stays in step without buffering what would be dropped anyway.
class Parser {
public:
    // True when byte completes a frame with a good checksum; frame() is then valid until the next
    // push().
    bool push(uint8_t byte);
    const Frame& frame() const { return frame_; }
    // A datagram ended (UDP): a frame still in progress was cut off and is counted as truncated.
    void end_of_datagram();
    const ParserCounters& counters() const { return counters_; }

private:
    enum class State : uint8_t { Idle,
                                 Header,
                                 Payload,
                                 Checksum,
                                 Signature,
                                 Skip };
    enum class SkipReason : uint8_t { Unknown,
                                      Overlong,
                                      Truncated };
    void start_frame(uint8_t start);
    void header_done();
    bool checksum_done();
    void skip(SkipReason reason, size_t bytes);

    State state_ = State::Idle;
    SkipReason skip_reason_ = SkipReason::Unknown;
    uint8_t version_ = 2;
    size_t index_ = 0;   // bytes of the current part received
    size_t needed_ = 0;  // bytes of the current part expected
    uint16_t crc_ = 0;
    uint16_t received_crc_ = 0;
    uint8_t crc_extra_ = 0;
    ParserCounters counters_;
    Frame frame_;
};

}  // namespace mavlink
