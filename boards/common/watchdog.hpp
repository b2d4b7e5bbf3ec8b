#pragma once
#include <cstdint>

namespace boards {

// A board's hardware watchdog: armed once at start with a timeout, fed by the main loop after
// every scheduler tick (and while it waits for one). A task that never returns stops the
// feeding and the watchdog resets the board, which boots disarmed like any other start.
class Watchdog {
public:
    virtual ~Watchdog() = default;
    virtual void start(uint32_t timeout_ms) = 0;
    virtual void feed() = 0;
};

// Why the board last started, kept across a warm reset in .noinit RAM: the watchdog's
// interrupt, the last thing it runs before the reset, leaves its mark.
enum class ResetCause : uint32_t { PowerOn = 0,
                                   Watchdog = 0x57444F47 /* "WDOG" */ };
void note_watchdog_reset();
// The cause of this start, read once at boot (the mark is cleared for the next one).
ResetCause take_reset_cause();

}  // namespace boards
