#pragma once
#include <cstdint>

#include "boards/common/flash_sector.hpp"

namespace fmuv3 {

// A parameter sector of the STM32F427VI: its 2 MiB are two banks, and the store takes the last
// two sectors of bank 2 (22 at 0x081C0000 and 23 at 0x081E0000, 128 KiB each) while the code
// runs from bank 1, so erasing (1-2 s for 128 KiB) and programming never stall instruction
// fetches (read-while-write between banks). Register sequences from RM0090 3.6.
class Stm32FlashSector : public boards::FlashSector {
public:
    static constexpr uint32_t kBytes = 128 * 1024;
    // The last two sectors of bank 2, in the linker script's PARAMS region.
    static constexpr uint32_t kFirstParamSector = 22;
    // Bank 2 mirrors bank 1: sectors 12-15 of 16 KiB, 16 of 64 KiB, then 17-23 of 128 KiB from
    // 0x08120000 (RM0090 table 6); only the 128 KiB ones are used here.
    static constexpr uint32_t address_of(uint32_t sector) { return 0x08120000u + (sector - 17u) * kBytes; }

    explicit Stm32FlashSector(uint32_t sector) : number_(sector), address_(address_of(sector)) {}

    uint32_t size_bytes() const override { return kBytes; }
    const uint8_t* data() const override { return reinterpret_cast<const uint8_t*>(address_); }
    bool erase() override;
    bool program_word(uint32_t offset, uint32_t value) override;

    // SNB field value of FLASH_CR for a sector: bank 2 sectors 12-23 are encoded 0x10 + (n - 12)
    // (RM0090 3.9.8).
    static constexpr uint32_t snb(uint32_t sector) { return sector < 12 ? sector : 0x10u + (sector - 12); }

private:
    uint32_t number_;
    uint32_t address_;
};
static_assert(Stm32FlashSector::address_of(23) == 0x081E0000u && Stm32FlashSector::address_of(22) == 0x081C0000u,
              "RM0090 table 6: sectors 22 and 23 at 0x081C0000 and 0x081E0000");

}  // namespace fmuv3
