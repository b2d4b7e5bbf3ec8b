#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/param_store.hpp"

namespace fmuv3 {

// hal::ParamStore in one flash sector. The STM32F427's 2 MiB are two banks; the store takes the
// last sector of bank 2 (sector 23, 128 KiB at 0x081E0000) while the code runs from bank 1, so
// erasing and programming never stall instruction fetches (read-while-write between banks).
//
// Layout, in 32-bit words: magic, byte length, then the bytes padded to a word. The magic is
// programmed last: a write cut short by a reset leaves no magic and reads back as empty, never as
// half a table (the firmware's own CRC then guards the content).
class FlashParamStore : public hal::ParamStore {
public:
    static constexpr uint32_t kSectorAddress = 0x081E0000;
    static constexpr uint32_t kSectorBytes = 128 * 1024;
    static constexpr uint32_t kSectorNumber = 23;
    static constexpr uint32_t kMagic = 0x31545350;  // "PST1"
    static constexpr uint32_t kHeaderBytes = 8;

    size_t capacity() const override { return kSectorBytes - kHeaderBytes; }
    size_t read(uint8_t* dst, size_t max_len) override;
    bool write(const uint8_t* src, size_t len) override;

    uint32_t write_failures() const { return write_failures_; }

    // SNB field value of FLASH_CR for a sector: bank 2 sectors 12-23 are encoded 0x10 + (n - 12)
    // (RM0090 3.9.8).
    static constexpr uint32_t snb(uint32_t sector) { return sector < 12 ? sector : 0x10u + (sector - 12); }

private:
    bool erase_sector();
    bool program_word(uint32_t address, uint32_t value);
    bool wait_idle();
    uint32_t write_failures_ = 0;
};

}  // namespace fmuv3
