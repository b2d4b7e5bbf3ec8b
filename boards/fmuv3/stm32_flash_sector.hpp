#pragma once
#include <cstdint>

#include "boards/common/flash_sector.hpp"

namespace fmuv3 {

// The parameter sector of the STM32F427VI: its 2 MiB are two banks, and the store takes the last
// sector of bank 2 (sector 23, 128 KiB at 0x081E0000) while the code runs from bank 1, so erasing
// (1-2 s for 128 KiB) and programming never stall instruction fetches (read-while-write between
// banks). Register sequences from RM0090 3.6.
class Stm32FlashSector : public boards::FlashSector {
public:
    static constexpr uint32_t kAddress = 0x081E0000;
    static constexpr uint32_t kBytes = 128 * 1024;
    static constexpr uint32_t kSectorNumber = 23;

    uint32_t size_bytes() const override { return kBytes; }
    const uint8_t* data() const override { return reinterpret_cast<const uint8_t*>(kAddress); }
    bool erase() override;
    bool program_word(uint32_t offset, uint32_t value) override;

    // SNB field value of FLASH_CR for a sector: bank 2 sectors 12-23 are encoded 0x10 + (n - 12)
    // (RM0090 3.9.8).
    static constexpr uint32_t snb(uint32_t sector) { return sector < 12 ? sector : 0x10u + (sector - 12); }
};

}  // namespace fmuv3
