#include "drivers/ethcan/ethcan_codec.hpp"

#include <cstring>

namespace ethcan {

void write_header(uint8_t* out, const uint8_t* dst_mac, const uint8_t* src_mac, const Header& header) {
    std::memcpy(out, dst_mac, 6);
    std::memcpy(out + 6, src_mac, 6);
    out[12] = static_cast<uint8_t>(kEtherType >> 8);
    out[13] = static_cast<uint8_t>(kEtherType & 0xFF);
    out[14] = kVersion;
    out[15] = header.count;
    out[16] = static_cast<uint8_t>(header.sequence & 0xFF);
    out[17] = static_cast<uint8_t>(header.sequence >> 8);
}

HeaderResult parse_header(const uint8_t* packet, size_t size, Header& out) {
    if (size < kEthernetHeaderBytes) return HeaderResult::TooShort;
    const uint16_t type = static_cast<uint16_t>((packet[12] << 8) | packet[13]);
    if (type != kEtherType) return HeaderResult::NotOurs;
    if (size < kHeaderBytes) return HeaderResult::TooShort;
    if (packet[14] != kVersion) return HeaderResult::BadVersion;
    out.count = packet[15];
    out.sequence = static_cast<uint16_t>(packet[16] | (packet[17] << 8));
    // An Ethernet sender may pad a short packet: more bytes than the records is fine, fewer not.
    if (out.count > kMaxRecords || kHeaderBytes + out.count * kRecordBytes > size) return HeaderResult::BadCount;
    return HeaderResult::Ok;
}

bool encode_record(const hal::CanFrame& frame, uint8_t* out) {
    if (frame.error() || frame.len > 8) return false;
    uint32_t id = frame.id & (frame.extended() ? 0x1FFFFFFFu : 0x7FFu);
    if (frame.extended()) id |= kIdExtended;
    if (frame.remote()) id |= kIdRemote;
    std::memset(out, 0, kRecordBytes);
    for (int i = 0; i < 4; ++i) out[i] = static_cast<uint8_t>(id >> (8 * i));
    out[4] = frame.len;
    if (!frame.remote()) std::memcpy(out + 8, frame.data, frame.len);
    return true;
}

bool decode_record(const uint8_t* record, hal::CanFrame& out) {
    if (record[4] > 8 || record[5] != 0 || record[6] != 0 || record[7] != 0) return false;
    uint32_t id = 0;
    for (int i = 0; i < 4; ++i) id |= static_cast<uint32_t>(record[i]) << (8 * i);
    hal::CanFrame f;
    f.flags = 0;
    if ((id & kIdExtended) != 0) f.flags |= hal::CanFrame::kExtendedFlag;
    if ((id & kIdRemote) != 0) f.flags |= hal::CanFrame::kRemoteFlag;
    f.id = id & (f.extended() ? 0x1FFFFFFFu : 0x7FFu);
    // An 11-bit identifier with bits above 0x7FF set is malformed, not silently truncated.
    if (!f.extended() && (id & 0x1FFFF800u) != 0) return false;
    f.len = record[4];
    if (!f.remote()) std::memcpy(f.data, record + 8, f.len);
    out = f;
    return true;
}

}  // namespace ethcan
