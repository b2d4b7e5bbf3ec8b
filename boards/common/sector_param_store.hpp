#pragma once
#include <cstddef>
#include <cstdint>

#include "boards/common/flash_sector.hpp"
#include "hal/param_store.hpp"

namespace boards {

// hal::ParamStore in one flash sector. Layout, in 32-bit words: magic, byte length, then the
// bytes padded to a word with erased (0xFF) bytes. The magic is programmed last: a write cut
// short by a reset or power loss leaves no magic and reads back as empty, never as half a
// table (the firmware's CRC over the table guards the content itself).
class SectorParamStore : public hal::ParamStore {
public:
    static constexpr uint32_t kMagic = 0x31545350;  // "PST1"
    static constexpr uint32_t kHeaderBytes = 8;

    explicit SectorParamStore(FlashSector& sector) : sector_(sector) {}

    size_t capacity() const override { return sector_.size_bytes() - kHeaderBytes; }
    size_t read(uint8_t* dst, size_t max_len) override;
    bool write(const uint8_t* src, size_t len) override;

    uint32_t write_failures() const { return write_failures_; }

private:
    FlashSector& sector_;
    uint32_t write_failures_ = 0;
};

}  // namespace boards
