#pragma once
#include <cstddef>
#include <cstdint>

#include "boards/common/byte_ring.hpp"

namespace boards {

// What a UART carries, which decides how a write() goes into its transmit ring.
enum class UartMode : uint8_t {
    Console,  // text for a terminal: "\n" sent as "\r\n"; what does not fit is left to a retry
    Bytes,    // a byte stream whose writer resumes where a write stopped (SLCAN's own queue)
    Frames,   // whole frames (MAVLink): a write goes in entire or not at all, so the line never
              // carries a frame cut short, which would cost the receiver the next frame too
};

// Puts what fits of src into ring as mode says; returns the bytes of src taken (for Frames,
// len or 0). Shared by the boards' UART drivers; it touches no register.
size_t queue_transmit(ByteRing& ring, UartMode mode, const uint8_t* src, size_t len);

}  // namespace boards
