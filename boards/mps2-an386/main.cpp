// MPS2 AN386 (the Cortex-M4F board QEMU emulates): builds the board's hal implementations into
// a hal::Board and hands it to the flight application. Nothing else belongs here.
//
// UART0: the console. UART1: the CAN link as SLCAN lines (QEMU has no CAN controller for this
// board), carrying the Cyphal node and every CAN peripheral's driver.
#include "boards/common/absent_devices.hpp"
#include "boards/common/board_command.hpp"
#include "boards/common/can_stack.hpp"
#include "boards/common/cortex_m.hpp"
#include "boards/common/reboot_command.hpp"
#include "boards/common/retained_param_store.hpp"
#include "boards/common/startup.hpp"
#include "boards/common/systick_clock.hpp"
#include "boards/mps2-an386/cmsdk_uart.hpp"
#include "drivers/can_network/can_network_config.hpp"
#include "drivers/cyphal/cyphal_params.hpp"
#include "drivers/slcan/slcan_bus.hpp"
#include "firmware/app/flight_app.hpp"

namespace {

constexpr uint32_t kSysclkHz = 25000000;  // AN386 SYSCLK (QEMU: the same)
constexpr uint32_t kUart0Base = 0x40004000;
constexpr uint32_t kUart1Base = 0x40005000;
constexpr uint32_t kBaud = 115200;
constexpr size_t kParamStoreBytes = 4096;

mps2::CmsdkUart console_uart(kUart0Base, 0, 1, true);
mps2::CmsdkUart can_uart(kUart1Base, 2, 3, false);
boards::SysTickClock board_clock(kSysclkHz);
__attribute__((section(".noinit"))) boards::RetainedBytes<kParamStoreBytes> retained_params;
boards::RetainedParamStore<kParamStoreBytes> param_store(retained_params);
slcan::SlcanBus can_bus(can_uart, &board_clock);
boards::CanStack can_stack;
boards::AbsentCamera camera;  // camera detections over CAN are not defined yet

hal::Board board{board_clock,
                 console_uart,
                 param_store,
                 can_stack.imu(),
                 can_stack.position_fix(),
                 can_stack.motors(),
                 camera,
                 can_stack.range_finder(),
                 can_stack.gimbal(),
                 can_stack.io(),
                 &can_stack.status(),
                 "mps2-an386"};
app::FlightApp flight_app(board);

uint32_t console_rx_overruns() { return console_uart.rx_overruns(); }
boards::BoardStatus board_status{"mps2-an386", kSysclkHz, board_clock, "UART0 115200 8N1", &console_rx_overruns};

}  // namespace

extern "C" void board_systick_handler() { board_clock.on_tick(); }
extern "C" void board_uart0_rx_handler() { console_uart.on_rx_interrupt(); }
extern "C" void board_uart0_tx_handler() { console_uart.on_tx_interrupt(); }
extern "C" void board_uart1_rx_handler() { can_uart.on_rx_interrupt(); }
extern "C" void board_uart1_tx_handler() { can_uart.on_tx_interrupt(); }

void boards::panic_write(const char* text) { console_uart.write_blocking(text); }

int main() {
    console_uart.start(kSysclkHz, kBaud);
    can_uart.start(kSysclkHz, kBaud);
    if (!flight_app.params().add(kCyphalParams, kCyphalParamCount) ||
        !flight_app.params().add(can_network::kVehicleBusParams, can_network::kVehicleBusParamCount)) {
        boards::panic("CAN parameters rejected");
    }
    if (!flight_app.init()) boards::panic("flight application init failed");
    can_stack.build(can_bus, can_network::read_can_network_config(flight_app.params()));
    board_clock.start(flight_app.base_rate_hz());  // SysTick at the scheduler's base rate
    flight_app.console().add(boards::board_command(board_status));
    flight_app.console().add(boards::reboot_command());
    if (!flight_app.start()) boards::panic("flight application start failed");
    // One scheduler tick per SysTick; sleep in between.
    uint32_t last_tick = board_clock.ticks();
    for (;;) {
        while (board_clock.ticks() == last_tick) cortex_m::wait_for_interrupt();
        last_tick = board_clock.ticks();
        flight_app.tick();
    }
}
