#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "hal/param_store.hpp"

namespace boards {

// Parameter bytes in RAM that the reset handler does not clear (section .noinit): they survive
// a warm reset (the console's `reboot`, a watchdog) but not a power cycle, like battery-backed
// SRAM. A magic word and a length check tell kept contents from power-on garbage; the
// firmware's CRC over the table catches the rest.
template <size_t Capacity>
struct RetainedBytes {
    uint32_t magic;
    uint32_t length;
    uint8_t bytes[Capacity];
};

template <size_t Capacity>
class RetainedParamStore : public hal::ParamStore {
public:
    static constexpr uint32_t kMagic = 0x52505331;  // "RPS1"

    // storage must be placed in .noinit by the board.
    explicit RetainedParamStore(RetainedBytes<Capacity>& storage) : storage_(storage) {}

    size_t capacity() const override { return Capacity; }
    size_t read(uint8_t* dst, size_t max_len) override {
        if (storage_.magic != kMagic || storage_.length > Capacity) return 0;
        const size_t n = storage_.length < max_len ? storage_.length : max_len;
        std::memcpy(dst, storage_.bytes, n);
        return n;
    }
    bool write(const uint8_t* src, size_t len) override {
        if (len > Capacity) return false;
        storage_.magic = 0;  // invalid while being rewritten
        std::memcpy(storage_.bytes, src, len);
        storage_.length = static_cast<uint32_t>(len);
        storage_.magic = kMagic;
        return true;
    }

private:
    RetainedBytes<Capacity>& storage_;
};

}  // namespace boards
