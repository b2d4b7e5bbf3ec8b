#include "boards/common/board_command.hpp"

#include "boards/common/startup.hpp"

namespace boards {

namespace {

bool run_board(void* context, const core::Args&, core::Printer& out) {
    const BoardStatus& s = *static_cast<const BoardStatus*>(context);
    out.printf("board %s: core clock %lu Hz, SysTick %lu Hz\n", s.name, static_cast<unsigned long>(s.core_hz),
               static_cast<unsigned long>(s.clock.tick_hz()));
    out.printf("profile clock: %s\n", s.clock.uses_cycle_counter() ? "DWT cycle counter"
                                                                   : "SysTick count (no running DWT cycle counter)");
    out.printf("main stack: high water %u of %u bytes\n", static_cast<unsigned>(stack_high_water_bytes()),
               static_cast<unsigned>(stack_size_bytes()));
    out.printf("console: %s, %lu receive bytes lost\n", s.console_port,
               static_cast<unsigned long>(s.console_rx_overruns()));
    if (s.print_more != nullptr) s.print_more(out);
    return true;
}

}  // namespace

core::ConsoleCommand board_command(BoardStatus& status) {
    return core::ConsoleCommand{"board", "board: clocks, time source, stack high water, UART losses", &run_board,
                                &status};
}

}  // namespace boards
