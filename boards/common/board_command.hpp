#pragma once
#include <cstdint>

#include "boards/common/systick_clock.hpp"
#include "firmware/core/console.hpp"

namespace boards {

// What the console's `board` command reports: the things only the board knows (clock tree,
// time source, stack use, UART losses).
struct BoardStatus {
    const char* name;
    uint32_t core_hz;
    const SysTickClock& clock;
    const char* console_port;                          // e.g. "UART0 115200 8N1"
    uint32_t (*console_rx_overruns)();                 // bytes lost on console receive
    void (*print_more)(core::Printer& out) = nullptr;  // board-specific lines, may be null
};

// `board`: one screen of board facts. Register with console.add(board_command(status)).
core::ConsoleCommand board_command(BoardStatus& status);

}  // namespace boards
