#include "boards/common/hang_command.hpp"

namespace boards {

namespace {

bool run_hang(void*, const core::Args&, core::Printer& out) {
    out.print("hanging the console task: the watchdog resets the board\n");
    for (;;) {
        // Interrupts stay on (the UART drains the line above); only the main loop stops.
        __asm__ volatile("" ::
                             : "memory");
    }
}

}  // namespace

core::ConsoleCommand hang_command() {
    return core::ConsoleCommand{"hang", "hang: never return from the console task (debug image: the watchdog test)",
                                &run_hang, nullptr};
}

}  // namespace boards
