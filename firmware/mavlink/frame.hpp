#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/mavlink/message_table.hpp"

namespace mavlink {

constexpr uint8_t kStartV1 = 0xFE;
constexpr uint8_t kStartV2 = 0xFD;
constexpr size_t kHeaderLenV1 = 6;   // start, len, seq, sysid, compid, msgid
constexpr size_t kHeaderLenV2 = 10;  // start, len, incompat, compat, seq, sysid, compid, msgid x3
constexpr size_t kChecksumLen = 2;
constexpr size_t kSignatureLen = 13;  // link ID, 48-bit timestamp, 48-bit signature
constexpr uint8_t kIncompatSigned = 0x01;
constexpr size_t kMaxFrame = kHeaderLenV2 + kMaxPayload + kChecksumLen + kSignatureLen;

// One received frame whose checksum matched. The payload is zero-extended to the message's full
// length, so a field the sender truncated (or a v1 sender never had) reads as zero. header and
// checksum are kept as received: a signature covers the frame's bytes exactly as sent.
struct Frame {
    uint8_t version = 2;
    uint8_t incompat_flags = 0;
    uint8_t compat_flags = 0;
    uint8_t seq = 0;
    uint8_t sysid = 0;
    uint8_t compid = 0;
    uint32_t msgid = 0;
    uint8_t wire_len = 0;
    uint8_t header[kHeaderLenV2] = {};
    uint8_t payload[kMaxPayload] = {};
    uint16_t checksum = 0;
    uint8_t signature[kSignatureLen] = {};

    bool is_signed() const { return (incompat_flags & kIncompatSigned) != 0; }
    size_t header_len() const { return version == 1 ? kHeaderLenV1 : kHeaderLenV2; }
};

}  // namespace mavlink
