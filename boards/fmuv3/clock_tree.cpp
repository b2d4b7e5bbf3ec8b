#include "boards/fmuv3/clock_tree.hpp"

#include "boards/fmuv3/stm32f4_regs.hpp"

namespace fmuv3 {

using stm32::reg;

namespace {

// Generous bound on polling an oscillator: HSE start-up is specified at a few ms, and at the
// 16 MHz reset clock this is tens of ms.
constexpr uint32_t kStartupPolls = 500000;

bool wait_for(uint32_t address, uint32_t mask, uint32_t value) {
    for (uint32_t k = 0; k < kStartupPolls; ++k) {
        if ((reg(address) & mask) == value) return true;
    }
    return false;
}

uint32_t pllcfgr(const PllConfig& c, bool from_hse) {
    return c.m | (c.n << 6) | (((c.p / 2) - 1) << 16) | (from_hse ? stm32::rcc::kPllcfgrSrcHse : 0u) |
           (c.q << 24);
}

}  // namespace

ClockTreeStatus configure_clock_tree() {
    namespace rcc = stm32::rcc;
    namespace flash = stm32::flash;

    reg(rcc::kApb1enr) |= rcc::kApb1PwrEn;
    reg(stm32::pwr::kCr) |= stm32::pwr::kCrVosScale1;

    reg(rcc::kCr) |= rcc::kCrHseon;
    const bool hse = wait_for(rcc::kCr, rcc::kCrHserdy, rcc::kCrHserdy);
    if (!hse) {
        reg(rcc::kCr) &= ~rcc::kCrHseon;
        reg(rcc::kCr) |= rcc::kCrHsion;
        wait_for(rcc::kCr, rcc::kCrHsirdy, rcc::kCrHsirdy);
    }

    reg(rcc::kCr) &= ~rcc::kCrPllon;
    wait_for(rcc::kCr, rcc::kCrPllrdy, 0);
    reg(rcc::kPllcfgr) = pllcfgr(hse ? kPllFromHse : kPllFromHsi, hse);
    reg(rcc::kCr) |= rcc::kCrPllon;
    ClockTreeStatus status;
    status.crystal = hse;
    if (!wait_for(rcc::kCr, rcc::kCrPllrdy, rcc::kCrPllrdy)) return status;  // stay on HSI

    // 5 wait states for 150-168 MHz at 2.7-3.6 V (RM0090 table 10), before the clock goes up.
    reg(flash::kAcr) = (reg(flash::kAcr) & ~flash::kAcrLatencyMask) | 5u | flash::kAcrPrften | flash::kAcrIcen |
                       flash::kAcrDcen;
    wait_for(flash::kAcr, flash::kAcrLatencyMask, 5u);  // the new latency must be in effect first
    // AHB /1, APB1 /4, APB2 /2 (HPRE bits 4-7, PPRE1 10-12, PPRE2 13-15).
    reg(rcc::kCfgr) = (reg(rcc::kCfgr) & ~((0xFu << 4) | (7u << 10) | (7u << 13))) | rcc::kCfgrPpre1Div4 | rcc::kCfgrPpre2Div2;
    reg(rcc::kCfgr) = (reg(rcc::kCfgr) & ~rcc::kCfgrSwMask) | rcc::kCfgrSwPll;
    status.pll_running = wait_for(rcc::kCfgr, rcc::kCfgrSwsMask, rcc::kCfgrSwsPll);
    return status;
}

}  // namespace fmuv3
