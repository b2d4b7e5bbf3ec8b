#include "boards/common/watchdog.hpp"

namespace boards {
namespace {
// Not cleared by the reset handler: a power-on leaves garbage here, which reads as PowerOn
// unless it happens to be the one magic value.
__attribute__((section(".noinit"))) volatile uint32_t g_reset_mark;
}  // namespace

void note_watchdog_reset() { g_reset_mark = static_cast<uint32_t>(ResetCause::Watchdog); }

ResetCause take_reset_cause() {
    const bool watchdog = g_reset_mark == static_cast<uint32_t>(ResetCause::Watchdog);
    g_reset_mark = 0;
    return watchdog ? ResetCause::Watchdog : ResetCause::PowerOn;
}

}  // namespace boards
