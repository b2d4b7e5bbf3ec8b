#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/mavlink/frame.hpp"

namespace mavlink {

constexpr size_t kSigningKeyLen = 32;

// The 48-bit signature of a MAVLink 2 frame (the specification's "Message Signing"): the first
// 6 bytes of SHA-256(secret key, header, payload, checksum, link ID, 48-bit timestamp), over the
// frame's bytes exactly as received.
void frame_signature(const uint8_t key[kSigningKeyLen], const Frame& f, uint8_t out[6]);

struct SigningCounters {
    uint32_t accepted = 0;
    uint32_t unsigned_refused = 0;
    uint32_t bad_signature = 0;
    uint32_t replayed = 0;
};

// Checks received frames while signing is on: a frame must be signed with the key, and its
// timestamp newer than the last one accepted from the same (system, component, link) stream, so
// a recorded frame sent again is refused. The vehicle has no calendar clock, so a new stream's
// first timestamp is taken as it comes; kStreams streams are remembered, the oldest forgotten.
class SignatureCheck {
public:
    static constexpr size_t kStreams = 4;
    enum class Verdict : uint8_t { Accepted,
                                   Unsigned,
                                   BadSignature,
                                   Replayed };

    void set_key(const uint8_t key[kSigningKeyLen]);
    Verdict check(const Frame& f);
    const SigningCounters& counters() const { return counters_; }

private:
    struct Stream {
        uint8_t sysid = 0, compid = 0, link_id = 0;
        bool used = false;
        uint64_t timestamp = 0;
    };
    uint8_t key_[kSigningKeyLen] = {};
    Stream streams_[kStreams];
    SigningCounters counters_;
};

}  // namespace mavlink
