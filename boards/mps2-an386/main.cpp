// MPS2 AN386 (the Cortex-M4F board QEMU emulates): builds the board's hal implementations into
// a hal::Board and hands it to the application. Nothing else belongs here.
#include "boards/common/absent_devices.hpp"
#include "boards/common/bringup_app.hpp"
#include "boards/common/cortex_m.hpp"
#include "boards/common/ram_param_store.hpp"
#include "boards/common/startup.hpp"
#include "boards/common/systick_clock.hpp"
#include "boards/mps2-an386/cmsdk_uart.hpp"

namespace {

constexpr uint32_t kSysclkHz = 25000000;  // AN386 SYSCLK (QEMU: the same)
constexpr uint32_t kBaseRateHz = 250;     // scheduler base rate = SysTick rate
constexpr uint32_t kUart0Base = 0x40004000;
constexpr uint32_t kUart0RxIrq = 0;
constexpr uint32_t kUart0TxIrq = 1;
constexpr uint32_t kConsoleBaud = 115200;

mps2::CmsdkUart console_uart(kUart0Base, kUart0RxIrq, kUart0TxIrq, true);
boards::SysTickClock board_clock(kSysclkHz, kBaseRateHz);
boards::RamParamStore<4096> param_store;
boards::AbsentImu imu;
boards::AbsentPositionFix position_fix;
boards::AbsentMotors motors;
boards::AbsentCamera camera;
boards::AbsentRangeFinder range_finder;
boards::AbsentGimbal gimbal;
boards::NoIo io;

hal::Board board{board_clock, console_uart, param_store, imu,    position_fix, motors,
                 camera,      range_finder, gimbal,      io,     nullptr};
boards::BringupApp app(board, "mps2-an386", kBaseRateHz);

}  // namespace

extern "C" void board_systick_handler() { board_clock.on_tick(); }
extern "C" void board_uart0_rx_handler() { console_uart.on_rx_interrupt(); }
extern "C" void board_uart0_tx_handler() { console_uart.on_tx_interrupt(); }

void boards::panic_write(const char* text) { console_uart.write_blocking(text); }

int main() {
    console_uart.start(kSysclkHz, kConsoleBaud);
    app.init();
    board_clock.start();
    // One scheduler tick per SysTick; sleep in between.
    uint32_t last_tick = board_clock.ticks();
    for (;;) {
        while (board_clock.ticks() == last_tick) cortex_m::wait_for_interrupt();
        last_tick = board_clock.ticks();
        app.tick();
    }
}
