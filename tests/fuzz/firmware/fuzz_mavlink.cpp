// libFuzzer target: the MAVLink link as it arrives from a ground station, any bytes. Every
// accepted frame is within its message's length, and encoding its payload again gives a frame
// that parses to the same message and zero-extended payload (what is read is what would be sent).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "firmware/mavlink/encoder.hpp"
#include "firmware/mavlink/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    mavlink::Parser parser;
    for (size_t k = 0; k < size; ++k) {
        if (!parser.push(data[k])) continue;
        const mavlink::Frame& f = parser.frame();
        const mavlink::MessageInfo* info = mavlink::find_message(f.msgid);
        if (info == nullptr || f.wire_len > info->max_len) std::abort();
        mavlink::Sender sender{f.sysid, f.compid, f.seq};
        uint8_t out[mavlink::kMaxFrame];
        const size_t n = mavlink::encode_frame(sender, f.msgid, f.payload, info->max_len, out, sizeof out);
        if (n == 0) std::abort();
        mavlink::Parser again;
        size_t accepted = 0;
        for (size_t j = 0; j < n; ++j) accepted += again.push(out[j]) ? 1 : 0;
        if (accepted != 1 || again.frame().msgid != f.msgid ||
            std::memcmp(again.frame().payload, f.payload, info->max_len) != 0) {
            std::abort();
        }
    }
    parser.end_of_datagram();
    const mavlink::ParserCounters& c = parser.counters();
    if (c.v1_frames > c.frames || c.signed_frames > c.frames) std::abort();
    return 0;
}
