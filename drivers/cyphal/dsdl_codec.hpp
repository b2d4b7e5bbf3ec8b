#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace cyphal {

// Little-endian primitive access for DSDL-serialized payloads. Reads past the end of the buffer
// yield zero bits: DSDL's implicit zero extension, which lets a receiver accept a shorter
// (older) version of a type without special cases.
class DsdlWriter {
public:
    DsdlWriter(uint8_t* buffer, size_t capacity) : buffer_(buffer), capacity_(capacity) {}
    void put_uint(uint64_t value, size_t bytes) {
        for (size_t i = 0; i < bytes; ++i) {
            if (size_ < capacity_) {
                buffer_[size_] = static_cast<uint8_t>(value >> (8 * i));
            }
            ++size_;
        }
    }
    void put_float32(float value) {
        uint32_t bits = 0;
        std::memcpy(&bits, &value, sizeof bits);
        put_uint(bits, 4);
    }
    // Bytes written, or would have been written: larger than the capacity means overflow.
    size_t size() const { return size_; }
    bool ok() const { return size_ <= capacity_; }

private:
    uint8_t* buffer_;
    size_t capacity_;
    size_t size_ = 0;
};

class DsdlReader {
public:
    DsdlReader(const uint8_t* buffer, size_t size) : buffer_(buffer), size_(size) {}
    uint64_t get_uint(size_t bytes) {
        uint64_t value = 0;
        for (size_t i = 0; i < bytes; ++i) {
            const uint64_t byte = offset_ < size_ ? buffer_[offset_] : 0u;
            value |= byte << (8 * i);
            ++offset_;
        }
        return value;
    }
    float get_float32() {
        const uint32_t bits = static_cast<uint32_t>(get_uint(4));
        float value = 0.f;
        std::memcpy(&value, &bits, sizeof value);
        return value;
    }

private:
    const uint8_t* buffer_;
    size_t size_;
    size_t offset_ = 0;
};

}  // namespace cyphal
