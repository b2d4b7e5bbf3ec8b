#pragma once
#include "firmware/core/console.hpp"

namespace boards {

// `hang`: the console task never returns, on purpose, so a test sees the watchdog reset the
// board. Only in images built with DC_DEBUG_COMMANDS (the QEMU development board), never in
// a flight image.
core::ConsoleCommand hang_command();

}  // namespace boards
