#pragma once
#include <cstdint>
#include <cstring>

#include "boards/common/flash_sector.hpp"

namespace boards {

// A FlashSector over RAM that the reset handler does not clear (the board places the bytes in
// .noinit): it survives a warm reset (the console's `reboot`, a watchdog) but not a power cycle,
// like battery-backed SRAM. Programming clears bits only, as NOR flash does, so the store above
// it behaves the same on either.
template <uint32_t Bytes>
class RamSector : public FlashSector {
public:
    static_assert(Bytes % 4 == 0, "whole words");
    explicit RamSector(uint8_t (&bytes)[Bytes]) : bytes_(bytes) {}

    uint32_t size_bytes() const override { return Bytes; }
    const uint8_t* data() const override { return bytes_; }
    bool erase() override {
        std::memset(bytes_, 0xFF, Bytes);
        return true;
    }
    bool program_word(uint32_t offset, uint32_t value) override {
        if (offset % 4 != 0 || offset + 4 > Bytes) return false;
        uint32_t old;
        std::memcpy(&old, bytes_ + offset, 4);
        const uint32_t now = old & value;
        std::memcpy(bytes_ + offset, &now, 4);
        return now == value;
    }

private:
    uint8_t (&bytes_)[Bytes];
};

}  // namespace boards
