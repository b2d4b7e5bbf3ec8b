#include "boards/fmuv3/flash_param_store.hpp"

#include <cstring>

#include "boards/common/cortex_m.hpp"
#include "boards/fmuv3/stm32f4_regs.hpp"

namespace fmuv3 {

using stm32::reg;
namespace flash = stm32::flash;

namespace {

const volatile uint32_t* word_at(uint32_t address) { return reinterpret_cast<const volatile uint32_t*>(address); }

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

}  // namespace

size_t FlashParamStore::read(uint8_t* dst, size_t max_len) {
    if (*word_at(kSectorAddress) != kMagic) return 0;  // erased (0xFFFFFFFF) or never completed
    const uint32_t length = *word_at(kSectorAddress + 4);
    if (length > capacity()) return 0;
    const size_t n = length < max_len ? length : max_len;
    std::memcpy(dst, reinterpret_cast<const void*>(kSectorAddress + kHeaderBytes), n);
    return n;
}

bool FlashParamStore::wait_idle() {
    // Sector erase of 128 KiB takes 1-2 s (datasheet); this bounds the wait at far more than
    // that at 168 MHz without ever hanging on a dead controller.
    for (uint32_t k = 0; k < 200000000u; ++k) {
        if ((reg(flash::kSr) & flash::kSrBsy) == 0) return (reg(flash::kSr) & flash::kSrErrors) == 0;
    }
    return false;
}

bool FlashParamStore::erase_sector() {
    reg(flash::kSr) = flash::kSrErrors | flash::kSrEop;  // write 1 to clear old flags
    reg(flash::kCr) = flash::kCrPsizeX32 | flash::kCrSer | (snb(kSectorNumber) << flash::kCrSnbShift);
    reg(flash::kCr) |= flash::kCrStrt;
    const bool ok = wait_idle();
    reg(flash::kCr) &= ~(flash::kCrSer | flash::kCrSnbMask);
    return ok;
}

bool FlashParamStore::program_word(uint32_t address, uint32_t value) {
    reg(flash::kCr) = flash::kCrPsizeX32 | flash::kCrPg;
    *reinterpret_cast<volatile uint32_t*>(address) = value;
    const bool ok = wait_idle();
    reg(flash::kCr) &= ~flash::kCrPg;
    return ok && *word_at(address) == value;
}

bool FlashParamStore::write(const uint8_t* src, size_t len) {
    if (len > capacity()) return false;
    bool ok;
    {
        FlashUnlock unlock;
        ok = erase_sector();
        for (size_t offset = 0; ok && offset < len; offset += 4) {
            uint32_t word = 0xFFFFFFFFu;  // a partial last word keeps its erased bytes
            std::memcpy(&word, src + offset, len - offset < 4 ? len - offset : 4);
            ok = program_word(kSectorAddress + kHeaderBytes + static_cast<uint32_t>(offset), word);
        }
        ok = ok && program_word(kSectorAddress + 4, static_cast<uint32_t>(len));
        ok = ok && program_word(kSectorAddress, kMagic);
    }
    // The flash accelerator's data cache may still hold the old sector contents.
    reg(flash::kAcr) &= ~flash::kAcrDcen;
    reg(flash::kAcr) |= flash::kAcrDcrst;
    reg(flash::kAcr) &= ~flash::kAcrDcrst;
    reg(flash::kAcr) |= flash::kAcrDcen;
    if (!ok) ++write_failures_;
    return ok;
}

}  // namespace fmuv3
