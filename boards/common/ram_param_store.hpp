#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "hal/param_store.hpp"

namespace boards {

// Parameter bytes kept in RAM: survives `param save` / `param load` within a run, not a reset.
// The QEMU board has no persistent medium to emulate.
template <size_t Capacity>
class RamParamStore : public hal::ParamStore {
public:
    size_t capacity() const override { return Capacity; }
    size_t read(uint8_t* dst, size_t max_len) override {
        const size_t n = length_ < max_len ? length_ : max_len;
        std::memcpy(dst, bytes_, n);
        return n;
    }
    bool write(const uint8_t* src, size_t len) override {
        if (len > Capacity) return false;
        std::memcpy(bytes_, src, len);
        length_ = len;
        return true;
    }

private:
    // Left without an initialiser so the object lands in .bss, not as 4 KiB of zeros in flash.
    uint8_t bytes_[Capacity];
    size_t length_ = 0;
};

}  // namespace boards
