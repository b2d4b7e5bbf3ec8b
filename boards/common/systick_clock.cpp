#include "boards/common/systick_clock.hpp"

#include "boards/common/cortex_m.hpp"
#include "boards/common/tick_time.hpp"

namespace boards {

using namespace cortex_m;

SysTickClock::SysTickClock(uint32_t core_hz) : core_hz_(core_hz), tick_hz_(1), reload_(0) {}

void SysTickClock::start(uint32_t tick_hz) {
    tick_hz_ = tick_hz == 0 ? 1 : tick_hz;
    const uint32_t cycles = core_hz_ / tick_hz_;
    reload_ = cycles - 1 > kSysTickMaxReload ? kSysTickMaxReload : cycles - 1;
    // Cycle counter: enable it, then check that it both exists and moves.
    reg(kDemcr) |= kDemcrTrcena;
    if ((reg(kDwtCtrl) & kDwtCtrlNoCycCnt) == 0) {
        reg(kDwtCyccnt) = 0;
        reg(kDwtCtrl) |= kDwtCtrlCyccntena;
        const uint32_t first = reg(kDwtCyccnt);
        for (volatile int i = 0; i < 100; ++i) {
        }
        use_dwt_ = reg(kDwtCyccnt) != first;
    }
    dwt_last_ = use_dwt_ ? reg(kDwtCyccnt) : 0;

    reg(kSysTickRvr) = reload_;
    reg(kSysTickCvr) = 0;
    // SysTick gets the highest priority: its handler is a few instructions, and every other
    // handler that reads the clock (CAN receive time stamps) must never run between the counter's
    // reload and the tick count's increment, or it would see time step back by a tick.
    reg(kScbShpr3) = reg(kScbShpr3) & 0x00FFFFFFu;
    reg(kSysTickCsr) = kSysTickCsrEnable | kSysTickCsrTickInt | kSysTickCsrProcessorClock;
}

void SysTickClock::on_tick() {
    ticks_ = ticks_ + 1;
    if (use_dwt_) (void)profile_ns();  // keeps the 64-bit extension in step with the wraps
}


SysTickClock::Reading SysTickClock::read() const {
    // A tick may have wrapped the counter without the handler having run yet (interrupts off, or
    // a higher-priority handler is reading the clock). The pending bit tells; the count is
    // re-read after seeing it so that it belongs to the new period.
    for (;;) {
        const uint32_t t0 = ticks_;
        const uint32_t before = reg(kSysTickCvr);
        const bool pending = (reg(kScbIcsr) & kScbIcsrPendstset) != 0;
        const uint32_t after = reg(kSysTickCvr);
        if (ticks_ != t0) continue;  // the handler ran in between: start over
        if (pending) return Reading{static_cast<uint64_t>(t0) + 1, reload_ - after};
        return Reading{t0, reload_ - before};
    }
}

uint64_t SysTickClock::now_us() const {
    if (reload_ == 0) return 0;  // not started
    const Reading r = read();
    return tick_time(r.ticks, r.cycles_in_tick, tick_hz_, core_hz_, 1000000u);
}

uint64_t SysTickClock::profile_ns() const {
    if (!use_dwt_) {
        if (reload_ == 0) return 0;
        const Reading r = read();
        return tick_time(r.ticks, r.cycles_in_tick, tick_hz_, core_hz_, 1000000000u);
    }
    InterruptLock lock;
    const uint32_t now = reg(kDwtCyccnt);
    if (now < dwt_last_) ++dwt_high_;
    dwt_last_ = now;
    const uint64_t cycles = (static_cast<uint64_t>(dwt_high_) << 32) | now;
    return scale(cycles, 1000000000u, core_hz_);
}

}  // namespace boards
