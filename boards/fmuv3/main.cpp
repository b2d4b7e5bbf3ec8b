// Pixhawk FMUv3-class flight controller (STM32F427VI): builds the board's hal implementations
// (a hal::Platform, then the CAN stack's hal::Devices) and hands them to the flight application. Nothing else belongs here.
#include "boards/common/board_command.hpp"
#include "boards/common/can_stack.hpp"
#include "boards/common/cortex_m.hpp"
#include "boards/common/reboot_command.hpp"
#include "boards/common/dual_sector_param_store.hpp"
#include "boards/common/startup.hpp"
#include "boards/common/systick_clock.hpp"
#include "boards/fmuv3/bxcan.hpp"
#include "boards/fmuv3/clock_tree.hpp"
#include "boards/fmuv3/iwdg.hpp"
#include "boards/fmuv3/stm32_flash_sector.hpp"
#include "boards/fmuv3/stm32f4_regs.hpp"
#include "boards/fmuv3/usart.hpp"
#include "boards/common/network/can_network_params.hpp"
#include "firmware/app/flight_app.hpp"

#include <optional>

namespace {

// The console on UART7 (PE7 RX, PE8 TX, alternate function 8): the FMUv3 debug port.
constexpr uint32_t kConsolePinRx = 7;
constexpr uint32_t kConsolePinTx = 8;
constexpr uint32_t kUart7Af = 8;
constexpr uint32_t kConsoleBaud = 115200;
// TELEM1, the ground station's MAVLink radio: USART2 (PD5 TX, PD6 RX, alternate function 7) at
// PX4's default 57600 8N1, no flow control (the port's CTS/RTS, PD3/PD4, are left alone).
constexpr uint32_t kTelemPinTx = 5;
constexpr uint32_t kTelemPinRx = 6;
constexpr uint32_t kUsart2Af = 7;
constexpr uint32_t kTelemBaud = 57600;
constexpr uint32_t kCanBitrate = 1000000;  // Cyphal/CAN on classic CAN at 1 Mbit/s

// Each port's rings sized for its link (a power of two each), as on the mps2-an386: the console
// takes a typed line (160 characters) and the longest reply but `param show` (`top`, 1.6 KB);
// TELEM1 a ground station's burst in, and out 0.18 s of the line at 57600 (a 50 Hz run's frames
// with room to spare; a parameter list waits for room rather than losing values).
alignas(4) uint8_t console_rx[256];
alignas(4) uint8_t console_tx[2048];
alignas(4) uint8_t telem_rx[512];
alignas(4) uint8_t telem_tx[1024];
fmuv3::Usart console_uart(stm32::usart::kUart7, stm32::irq::kUart7, boards::UartMode::Console, console_rx, console_tx);
fmuv3::Usart telem_uart(stm32::usart::kUsart2, stm32::irq::kUsart2, boards::UartMode::Frames, telem_rx, telem_tx);
boards::SysTickClock board_clock(fmuv3::kSysclkHz);
fmuv3::Stm32FlashSector param_sector_a(fmuv3::Stm32FlashSector::kFirstParamSector);
fmuv3::Stm32FlashSector param_sector_b(fmuv3::Stm32FlashSector::kFirstParamSector + 1);
boards::DualSectorParamStore param_store(param_sector_a, param_sector_b);
fmuv3::Bxcan can1(board_clock);
// Sonar, gimbal, navigation node (IMU, position fix, magnetometer), camera and ESCs are Cyphal nodes on CAN1;
// the stack is built once the parameters are loaded.
boards::CanStack can_stack;

const hal::Platform platform{board_clock, console_uart, param_store, "fmuv3"};
app::FlightApp flight_app(platform);
std::optional<hal::Devices> devices;  // the CAN stack's, with TELEM1

uint32_t console_rx_overruns() { return console_uart.rx_overruns(); }
void print_telem(core::Printer& out) {
    out.printf("MAVLink: TELEM1 (USART2) 57600 8N1, %lu receive bytes lost, transmit ring %lu of %lu bytes at most\n",
               static_cast<unsigned long>(telem_uart.rx_overruns()), static_cast<unsigned long>(telem_uart.tx_ring().high_water()),
               static_cast<unsigned long>(telem_uart.tx_ring().capacity()));
}
boards::BoardStatus board_status{"fmuv3 (STM32F427VI)", fmuv3::kSysclkHz, board_clock, "UART7 115200 8N1",
                                 &console_rx_overruns, &print_telem};

void start_console_uart() {
    stm32::reg(stm32::rcc::kAhb1enr) |= stm32::rcc::kAhb1GpioeEn;
    stm32::reg(stm32::rcc::kApb1enr) |= stm32::rcc::kApb1Uart7En;
    cortex_m::data_sync_barrier();  // the clock enable must land before the first access
    stm32::gpio::set_alternate(stm32::gpio::kPortE, kConsolePinRx, kUart7Af);
    stm32::gpio::set_alternate(stm32::gpio::kPortE, kConsolePinTx, kUart7Af);
    console_uart.start(fmuv3::kApb1Hz, kConsoleBaud);
}

void start_telem_uart() {
    stm32::reg(stm32::rcc::kAhb1enr) |= stm32::rcc::kAhb1GpiodEn;
    stm32::reg(stm32::rcc::kApb1enr) |= stm32::rcc::kApb1Usart2En;
    cortex_m::data_sync_barrier();
    stm32::gpio::set_alternate(stm32::gpio::kPortD, kTelemPinTx, kUsart2Af);
    stm32::gpio::set_alternate(stm32::gpio::kPortD, kTelemPinRx, kUsart2Af);
    telem_uart.start(fmuv3::kApb1Hz, kTelemBaud);  // USART2 is on APB1
}

}  // namespace

extern "C" void board_systick_handler() { board_clock.on_tick(); }
extern "C" void board_uart7_handler() { console_uart.on_interrupt(); }
extern "C" void board_usart2_handler() { telem_uart.on_interrupt(); }
extern "C" void board_can1_tx_handler() { can1.on_tx_interrupt(); }
extern "C" void board_can1_rx0_handler() { can1.on_rx0_interrupt(); }
extern "C" void board_can1_sce_handler() { can1.on_status_interrupt(); }

void boards::panic_write(const char* text) { console_uart.write_blocking(text); }

int main() {
    const bool watchdog_reset = fmuv3::Iwdg::take_reset_flag();
    const fmuv3::ClockTreeStatus clocks = fmuv3::configure_clock_tree();
    start_console_uart();
    start_telem_uart();
    if (watchdog_reset) boards::panic_write("reset by the watchdog\r\n");
    if (!clocks.crystal) boards::panic_write("warning: 24 MHz crystal did not start, PLL from HSI\r\n");
    if (!clocks.pll_running) boards::panic_write("warning: PLL not running: core at 16 MHz, all rates wrong\r\n");
    boards::CanNetworkSettings network;
    if (!network.add(flight_app.params())) boards::panic("CAN parameters rejected");
    if (!flight_app.init()) boards::panic("flight application init failed");
    // Accept every extended data frame: the Cyphal node filters by port in software, and one
    // hardware filter keeps the configuration independent of the subject-ID parameters.
    if (!can1.start(fmuv3::kApb1Hz, kCanBitrate, fmuv3::bxcan::accept_all_extended())) {
        boards::panic_write("warning: CAN1 did not join the bus (no transceiver or bus?); CAN stays down\r\n");
    }
    devices.emplace(can_stack.build(can1, network.config()));
    devices->mavlink = &telem_uart;
    devices->mavlink_datagrams = false;            // a byte stream: frames end where their length says
    board_clock.start(flight_app.base_rate_hz());  // SysTick at the scheduler's base rate
    flight_app.console().add(boards::board_command(board_status));
    flight_app.console().add(boards::reboot_command());
    if (!flight_app.start(*devices)) boards::panic("flight application start failed");
    // 2 s, as ArduPilot's: a tick that never returns resets the board, which boots disarmed.
    fmuv3::Iwdg watchdog;
    watchdog.start(2000);
    uint32_t last_tick = board_clock.ticks();
    for (;;) {
        while (board_clock.ticks() == last_tick) cortex_m::wait_for_interrupt();
        last_tick = board_clock.ticks();
        flight_app.tick();
        watchdog.feed();
    }
}
