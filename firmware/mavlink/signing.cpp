#include "firmware/mavlink/signing.hpp"

#include <cstring>

#include "firmware/mavlink/sha256.hpp"

namespace mavlink {

void frame_signature(const uint8_t key[kSigningKeyLen], const Frame& f, uint8_t out[6]) {
    Sha256 h;
    h.update(key, kSigningKeyLen);
    h.update(f.header, f.header_len());
    h.update(f.payload, f.wire_len);
    const uint8_t crc[2] = {static_cast<uint8_t>(f.checksum & 0xFF), static_cast<uint8_t>(f.checksum >> 8)};
    h.update(crc, 2);
    h.update(f.signature, 7);  // link ID and timestamp
    uint8_t digest[Sha256::kDigestLen];
    h.finish(digest);
    std::memcpy(out, digest, 6);
}

void SignatureCheck::set_key(const uint8_t key[kSigningKeyLen]) {
    if (std::memcmp(key, key_, kSigningKeyLen) == 0) return;
    std::memcpy(key_, key, kSigningKeyLen);
    // A new key starts new streams: timestamps under the old one say nothing.
    for (Stream& s : streams_) s = Stream{};
}

SignatureCheck::Verdict SignatureCheck::check(const Frame& f) {
    if (f.version != 2 || !f.is_signed()) {
        ++counters_.unsigned_refused;
        return Verdict::Unsigned;
    }
    uint8_t expected[6];
    frame_signature(key_, f, expected);
    if (std::memcmp(expected, f.signature + 7, 6) != 0) {
        ++counters_.bad_signature;
        return Verdict::BadSignature;
    }
    uint64_t timestamp = 0;
    for (int k = 0; k < 6; ++k) timestamp |= static_cast<uint64_t>(f.signature[1 + k]) << (8 * k);
    const uint8_t link_id = f.signature[0];
    Stream* slot = nullptr;
    Stream* oldest = &streams_[0];
    for (Stream& s : streams_) {
        if (s.used && s.sysid == f.sysid && s.compid == f.compid && s.link_id == link_id) slot = &s;
        if (!s.used || (oldest->used && s.timestamp < oldest->timestamp)) oldest = &s;
    }
    if (slot != nullptr && timestamp <= slot->timestamp) {
        ++counters_.replayed;
        return Verdict::Replayed;
    }
    if (slot == nullptr) {
        slot = oldest;
        slot->used = true;
        slot->sysid = f.sysid;
        slot->compid = f.compid;
        slot->link_id = link_id;
    }
    slot->timestamp = timestamp;
    ++counters_.accepted;
    return Verdict::Accepted;
}

}  // namespace mavlink
