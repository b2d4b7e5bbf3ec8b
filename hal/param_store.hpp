#pragma once
#include <cstddef>
#include <cstdint>

namespace hal {

// Persistent bytes for the parameter table: a flash sector on a board, a file or RAM on the host.
// The format and its integrity check belong to the firmware; the store only keeps bytes.
class ParamStore {
public:
    virtual ~ParamStore() = default;
    virtual size_t capacity() const = 0;
    // Reads up to max_len bytes from the start; returns how many were stored (0 when empty).
    virtual size_t read(uint8_t* dst, size_t max_len) = 0;
    // Replaces the whole content; false when it does not fit or the medium failed.
    virtual bool write(const uint8_t* src, size_t len) = 0;
};

}  // namespace hal
