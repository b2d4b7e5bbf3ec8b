// MPS2 AN386 (the Cortex-M4F board QEMU emulates): builds the board's hal implementations into
// a hal::Board and hands it to the flight application. Nothing else belongs here.
#include "boards/common/absent_devices.hpp"
#include "boards/common/board_command.hpp"
#include "boards/common/cortex_m.hpp"
#include "boards/common/ram_param_store.hpp"
#include "boards/common/startup.hpp"
#include "boards/common/systick_clock.hpp"
#include "boards/mps2-an386/cmsdk_uart.hpp"
#include "firmware/app/flight_app.hpp"

namespace {

constexpr uint32_t kSysclkHz = 25000000;  // AN386 SYSCLK (QEMU: the same)
constexpr uint32_t kUart0Base = 0x40004000;
constexpr uint32_t kUart0RxIrq = 0;
constexpr uint32_t kUart0TxIrq = 1;
constexpr uint32_t kConsoleBaud = 115200;

mps2::CmsdkUart console_uart(kUart0Base, kUart0RxIrq, kUart0TxIrq, true);
boards::SysTickClock board_clock(kSysclkHz);
boards::RamParamStore<4096> param_store;
// Sensors and actuators arrive over CAN (SLCAN on UART1) with the HIL bridge; until then the
// board reports them absent.
boards::AbsentImu imu;
boards::AbsentPositionFix position_fix;
boards::AbsentMotors motors;
boards::AbsentCamera camera;
boards::AbsentRangeFinder range_finder;
boards::AbsentGimbal gimbal;
boards::NoIo io;

hal::Board board{board_clock, console_uart, param_store, imu, position_fix, motors, camera,
                 range_finder, gimbal,      io,          nullptr, "mps2-an386"};
app::FlightApp flight_app(board);

uint32_t console_rx_overruns() { return console_uart.rx_overruns(); }
boards::BoardStatus board_status{"mps2-an386", kSysclkHz, board_clock, "UART0 115200 8N1", &console_rx_overruns};

}  // namespace

extern "C" void board_systick_handler() { board_clock.on_tick(); }
extern "C" void board_uart0_rx_handler() { console_uart.on_rx_interrupt(); }
extern "C" void board_uart0_tx_handler() { console_uart.on_tx_interrupt(); }

void boards::panic_write(const char* text) { console_uart.write_blocking(text); }

int main() {
    console_uart.start(kSysclkHz, kConsoleBaud);
    if (!flight_app.init()) boards::panic("flight application init failed");
    board_clock.start(flight_app.base_rate_hz());  // SysTick at the scheduler's base rate
    flight_app.console().add(boards::board_command(board_status));
    if (!flight_app.start()) boards::panic("flight application start failed");
    // One scheduler tick per SysTick; sleep in between.
    uint32_t last_tick = board_clock.ticks();
    for (;;) {
        while (board_clock.ticks() == last_tick) cortex_m::wait_for_interrupt();
        last_tick = board_clock.ticks();
        flight_app.tick();
    }
}
