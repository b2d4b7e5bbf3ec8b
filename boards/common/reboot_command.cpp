#include "boards/common/reboot_command.hpp"

#include "boards/common/cortex_m.hpp"

namespace boards {

namespace {

constexpr uint32_t kAircr = 0xE000ED0C;
constexpr uint32_t kAircrVectKey = 0x05FAu << 16;
constexpr uint32_t kAircrSysResetReq = 1u << 2;

bool run_reboot(void*, const core::Args&, core::Printer& out) {
    out.print("rebooting\n");
    // Let the UART drain the message: a bounded wait, the transmit ring empties in well under
    // this at 115200 baud for one line.
    for (volatile uint32_t k = 0; k < 2000000; ++k) {
    }
    cortex_m::data_sync_barrier();
    cortex_m::reg(kAircr) = kAircrVectKey | kAircrSysResetReq;
    cortex_m::data_sync_barrier();
    for (;;) {
    }
}

}  // namespace

core::ConsoleCommand reboot_command() {
    return core::ConsoleCommand{"reboot", "reboot: reset the board (saved parameters load at boot)", &run_reboot,
                                nullptr};
}

}  // namespace boards
