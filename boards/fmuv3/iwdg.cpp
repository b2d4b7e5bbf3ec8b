#include "boards/fmuv3/iwdg.hpp"

#include "boards/common/cortex_m.hpp"

namespace fmuv3 {
namespace {

constexpr uint32_t kIwdgKr = 0x40003000;
constexpr uint32_t kIwdgPr = 0x40003004;
constexpr uint32_t kIwdgRlr = 0x40003008;
constexpr uint32_t kIwdgSr = 0x4000300C;
constexpr uint32_t kKeyStart = 0xCCCC;
constexpr uint32_t kKeyUnlock = 0x5555;
constexpr uint32_t kKeyFeed = 0xAAAA;
constexpr uint32_t kPr32 = 3;  // divider 32
constexpr uint32_t kRccCsr = 0x40023874;
constexpr uint32_t kRccCsrIwdgRstf = 1u << 29;
constexpr uint32_t kRccCsrRmvf = 1u << 24;

}  // namespace

void Iwdg::start(uint32_t timeout_ms) {
    using cortex_m::reg;
    reg(kIwdgKr) = kKeyStart;  // starts the LSI and the counter
    reg(kIwdgKr) = kKeyUnlock;
    reg(kIwdgPr) = kPr32;
    reg(kIwdgRlr) = reload_for(timeout_ms);
    // PVU and RVU: the new prescaler and reload cross into the LSI domain; bounded wait.
    for (uint32_t k = 0; k < 1000000u && (reg(kIwdgSr) & 0x3u) != 0; ++k) {
    }
    reg(kIwdgKr) = kKeyFeed;
}

void Iwdg::feed() { cortex_m::reg(kIwdgKr) = kKeyFeed; }

bool Iwdg::take_reset_flag() {
    using cortex_m::reg;
    const bool watchdog = (reg(kRccCsr) & kRccCsrIwdgRstf) != 0;
    reg(kRccCsr) |= kRccCsrRmvf;
    return watchdog;
}

}  // namespace fmuv3
