#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/can_bus.hpp"

namespace slcan {

// Lawicel / SLCAN ASCII frames (see shared/reference/can-formats.md):
//   tIIIL<data>   11-bit data frame       TIIIIIIIIL<data>   29-bit data frame
//   rIIIL         11-bit remote frame     RIIIIIIIIL         29-bit remote frame
// L is the length digit 0..8, data two hex digits a byte; each line ends with '\r'.
// Adapters with time stamps enabled (Z1) append four hex digits of milliseconds: accepted and
// ignored, since mission time comes from the receiver's clock.

// The longest line: 'T' + 8 id + 1 len + 16 data + 4 timestamp + '\r'.
constexpr size_t kMaxLineLength = 31;

enum class DecodeResult : uint8_t {
    Ok,
    Empty,            // nothing but the terminator
    NotAFrame,        // a command or reply line (S8, O, C, V, F, BEL...), not a frame
    BadIdentifier,    // wrong number of hex digits, or not hex
    IdOutOfRange,     // an 11-bit identifier above 0x7FF (29-bit above 0x1FFFFFFF cannot be written)
    BadLength,        // length digit missing or above 8
    BadData,          // fewer data digits than the length says, or not hex
    TrailingGarbage,  // characters after the data that are not a 4-digit time stamp
};

const char* decode_result_name(DecodeResult result);

// Writes the line for frame, '\r' included; returns its length, 0 when capacity is too small
// or the frame cannot be expressed (error frames, length above 8).
size_t encode_frame(const hal::CanFrame& frame, char* out, size_t capacity);

// Decodes one line; the trailing '\r' may be present or not. out.timestamp_us is left 0.
DecodeResult decode_frame(const char* line, size_t length, hal::CanFrame& out);

// Cuts a byte stream into lines at '\r' (a '\n' after it is skipped, BEL ends a line too, being
// the adapter's error reply). A line longer than kMaxLineLength is discarded up to its end and
// counted, so one garbled line cannot swallow the next.
class LineAssembler {
public:
    // True when byte completed a line; it is then line()/length() until the next push.
    bool push(uint8_t byte);
    const char* line() const { return line_; }
    size_t length() const { return ready_length_; }
    uint32_t overlong_lines() const { return overlong_; }

private:
    char line_[kMaxLineLength + 1] = {};
    size_t length_ = 0;
    size_t ready_length_ = 0;
    bool discarding_ = false;
    uint32_t overlong_ = 0;
};

}  // namespace slcan
