#include "firmware/mavlink/encoder.hpp"

#include <cstring>

#include "firmware/mavlink/crc_x25.hpp"

namespace mavlink {

size_t truncated_length(const uint8_t* payload, size_t len) {
    while (len > 1 && payload[len - 1] == 0) --len;
    return len;
}

size_t encode_frame(Sender& sender, uint32_t msgid, const uint8_t* payload, size_t len, uint8_t* out, size_t capacity) {
    const MessageInfo* info = find_message(msgid);
    if (info == nullptr || len > info->max_len) return 0;
    const size_t wire_len = len == 0 ? 0 : truncated_length(payload, len);
    const size_t total = kHeaderLenV2 + wire_len + kChecksumLen;
    if (total > capacity) return 0;
    out[0] = kStartV2;
    out[1] = static_cast<uint8_t>(wire_len);
    out[2] = 0;  // incompatibility flags: unsigned
    out[3] = 0;  // compatibility flags
    out[4] = sender.seq;
    out[5] = sender.sysid;
    out[6] = sender.compid;
    out[7] = static_cast<uint8_t>(msgid & 0xFF);
    out[8] = static_cast<uint8_t>((msgid >> 8) & 0xFF);
    out[9] = static_cast<uint8_t>((msgid >> 16) & 0xFF);
    if (wire_len > 0) std::memcpy(out + kHeaderLenV2, payload, wire_len);
    uint16_t crc = crc_accumulate(out + 1, kHeaderLenV2 - 1 + wire_len, kCrcInit);
    crc = crc_accumulate(info->crc_extra, crc);
    out[kHeaderLenV2 + wire_len] = static_cast<uint8_t>(crc & 0xFF);
    out[kHeaderLenV2 + wire_len + 1] = static_cast<uint8_t>(crc >> 8);
    ++sender.seq;
    return total;
}

}  // namespace mavlink
