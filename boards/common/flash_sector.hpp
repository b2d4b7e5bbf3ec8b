#pragma once
#include <cstdint>

namespace boards {

// One erasable NOR-flash sector, memory-mapped for reading: erase sets every bit to 1,
// programming can only clear bits. The chip-specific part of a flash-backed store.
class FlashSector {
public:
    virtual ~FlashSector() = default;
    virtual uint32_t size_bytes() const = 0;
    virtual const uint8_t* data() const = 0;
    virtual bool erase() = 0;
    // Programs one aligned 32-bit word at byte offset; false on a controller error or when the
    // read-back differs.
    virtual bool program_word(uint32_t offset, uint32_t value) = 0;
};

}  // namespace boards
