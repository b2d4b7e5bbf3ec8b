#include "boards/fmuv3/stm32_flash_sector.hpp"

#include "boards/fmuv3/stm32f4_regs.hpp"

namespace fmuv3 {

using stm32::reg;
namespace flash = stm32::flash;

namespace {

// Unlocks the flash controller for the lifetime of the object, then locks it again.
class FlashUnlock {
public:
    FlashUnlock() {
        if (reg(flash::kCr) & flash::kCrLock) {
            reg(flash::kKeyr) = flash::kKey1;
            reg(flash::kKeyr) = flash::kKey2;
        }
    }
    ~FlashUnlock() { reg(flash::kCr) |= flash::kCrLock; }
    FlashUnlock(const FlashUnlock&) = delete;
    FlashUnlock& operator=(const FlashUnlock&) = delete;
};

// A 128 KiB sector erase takes up to 2 s (datasheet); this bounds the wait far beyond that at
// 168 MHz without ever hanging on a dead controller.
bool wait_idle() {
    for (uint32_t k = 0; k < 200000000u; ++k) {
        if ((reg(flash::kSr) & flash::kSrBsy) == 0) return (reg(flash::kSr) & flash::kSrErrors) == 0;
    }
    return false;
}

// The flash accelerator's data cache may still hold the old sector contents.
void reset_data_cache() {
    reg(flash::kAcr) &= ~flash::kAcrDcen;
    reg(flash::kAcr) |= flash::kAcrDcrst;
    reg(flash::kAcr) &= ~flash::kAcrDcrst;
    reg(flash::kAcr) |= flash::kAcrDcen;
}

}  // namespace

bool Stm32FlashSector::erase() {
    FlashUnlock unlock;
    reg(flash::kSr) = flash::kSrErrors | flash::kSrEop;  // write 1 to clear old flags
    reg(flash::kCr) = flash::kCrPsizeX32 | flash::kCrSer | (snb(number_) << flash::kCrSnbShift);
    reg(flash::kCr) |= flash::kCrStrt;
    const bool ok = wait_idle();
    reg(flash::kCr) &= ~(flash::kCrSer | flash::kCrSnbMask);
    reset_data_cache();
    return ok;
}

bool Stm32FlashSector::program_word(uint32_t offset, uint32_t value) {
    if (offset % 4 != 0 || offset >= kBytes) return false;
    volatile uint32_t* target = reinterpret_cast<volatile uint32_t*>(address_ + offset);
    FlashUnlock unlock;
    reg(flash::kCr) = flash::kCrPsizeX32 | flash::kCrPg;
    *target = value;
    const bool ok = wait_idle();
    reg(flash::kCr) &= ~flash::kCrPg;
    reset_data_cache();
    return ok && *target == value;
}

}  // namespace fmuv3
