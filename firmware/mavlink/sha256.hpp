#pragma once
#include <cstddef>
#include <cstdint>

namespace mavlink {

// SHA-256 (FIPS 180-4), heap-free and incremental: MAVLink 2 signing hashes a key, a frame and
// its signature prefix as one message.
class Sha256 {
public:
    static constexpr size_t kDigestLen = 32;
    Sha256() { reset(); }
    void reset();
    void update(const uint8_t* data, size_t len);
    void finish(uint8_t digest[kDigestLen]);

private:
    void block(const uint8_t* p);
    uint32_t state_[8];
    uint8_t buffer_[64];
    size_t buffered_ = 0;
    uint64_t total_bytes_ = 0;
};

}  // namespace mavlink
