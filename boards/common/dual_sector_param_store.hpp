#pragma once
#include <cstddef>
#include <cstdint>

#include "boards/common/flash_sector.hpp"
#include "hal/param_store.hpp"

namespace boards {

// hal::ParamStore in two erasable sectors, one copy each, so that a save cut short at any byte
// (power lost, a reset) leaves the previous table readable: a save always goes to the sector
// that does not hold the newest valid copy, and it becomes valid with its last word.
// Layout of a copy, in 32-bit words: magic, sequence number, byte length, CRC-32 of the bytes,
// then the bytes padded to a word with erased (0xFF) bytes. Valid: the magic, a length that
// fits, and the CRC. Of two valid copies the one with the later sequence number (modulo 2^32)
// is read. The magic is programmed last: until then the copy being written is not valid.
class DualSectorParamStore : public hal::ParamStore {
public:
    static constexpr uint32_t kMagic = 0x32545350;  // "PST2"
    static constexpr uint32_t kHeaderBytes = 16;

    DualSectorParamStore(FlashSector& a, FlashSector& b) : sectors_{&a, &b} {}

    size_t capacity() const override;
    size_t read(uint8_t* dst, size_t max_len) override;
    bool write(const uint8_t* src, size_t len) override;

    uint32_t write_failures() const { return write_failures_; }
    // Which sector holds the copy read now (-1: none valid), and its sequence number.
    int newest() const;
    uint32_t sequence(int sector) const;

private:
    bool valid(int sector) const;

    FlashSector* sectors_[2];
    uint32_t write_failures_ = 0;
};

}  // namespace boards
