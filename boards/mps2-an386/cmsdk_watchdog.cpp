#include "boards/mps2-an386/cmsdk_watchdog.hpp"

#include "boards/common/cortex_m.hpp"

namespace mps2 {
namespace {

constexpr uint32_t kLoad = CmsdkWatchdog::kBase + 0x000;
constexpr uint32_t kControl = CmsdkWatchdog::kBase + 0x008;
constexpr uint32_t kIntClear = CmsdkWatchdog::kBase + 0x00C;
constexpr uint32_t kLock = CmsdkWatchdog::kBase + 0xC00;
constexpr uint32_t kUnlockKey = 0x1ACCE551;
constexpr uint32_t kControlIntEnable = 1u << 0;
constexpr uint32_t kControlResetEnable = 1u << 1;

}  // namespace

void CmsdkWatchdog::start(uint32_t timeout_ms) {
    using cortex_m::reg;
    reg(kLock) = kUnlockKey;
    reg(kLoad) = load_for(clock_hz_, timeout_ms);
    reg(kControl) = kControlIntEnable | kControlResetEnable;
    reg(kLock) = 0;  // locked again: a stray write cannot disarm it
}

void CmsdkWatchdog::feed() {
    using cortex_m::reg;
    reg(kLock) = kUnlockKey;
    reg(kIntClear) = 1;  // any value: clears the interrupt and reloads the counter
    reg(kLock) = 0;
}

}  // namespace mps2

// The watchdog's first expiry: note why the reset that follows happens, and return; the
// interrupt stays pending, so the second expiry resets the board.
extern "C" void board_nmi_handler() { boards::note_watchdog_reset(); }
