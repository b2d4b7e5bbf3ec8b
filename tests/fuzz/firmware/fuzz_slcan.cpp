// libFuzzer target: the board's SLCAN link as it arrives over the UART, any bytes. Lines are
// cut by the assembler and decoded; a frame that decodes is encoded again and must decode to
// the same frame (the one place a line is written is consistent with the one it is read by).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "drivers/slcan/slcan_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    slcan::LineAssembler lines;
    for (size_t k = 0; k < size; ++k) {
        if (!lines.push(data[k])) continue;
        hal::CanFrame frame;
        if (slcan::decode_frame(lines.line(), lines.length(), frame) != slcan::DecodeResult::Ok) continue;
        if (frame.len > 8) std::abort();  // a decoded frame never claims more than 8 bytes
        char text[slcan::kMaxLineLength + 1];
        const size_t n = slcan::encode_frame(frame, text, sizeof text);
        if (n == 0) std::abort();  // every decoded frame can be written
        hal::CanFrame again;
        if (slcan::decode_frame(text, n, again) != slcan::DecodeResult::Ok) std::abort();
        if (again.id != frame.id || again.len != frame.len || again.flags != frame.flags ||
            std::memcmp(again.data, frame.data, frame.len) != 0) {
            std::abort();
        }
    }
    return 0;
}
