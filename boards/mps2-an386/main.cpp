// MPS2 AN386 (the Cortex-M4F board QEMU emulates): builds the board's hal implementations into
// a hal::Platform, then the CAN stack's hal::Devices, and hands them to the flight application. Nothing else belongs here.
//
// UART0: the console. UART1: the CAN link as SLCAN lines (QEMU has no CAN controller for this
// board), carrying the Cyphal node and every CAN peripheral's driver; or, with CAN_LINK 1, the
// LAN9118 Ethernet carrying the same frames in packets (the HIL's fast link). UART2: the ground station's
// MAVLink link (dronecourse-hil --mavlink bridges it to UDP). In HIL lockstep, the ULog goes to a
// host file by semihosting (`ulog start`).
#include "boards/common/board_command.hpp"
#include "boards/common/can_stack.hpp"
#include "boards/common/cortex_m.hpp"
#include "boards/common/lockstep_clock.hpp"
#include "boards/common/reboot_command.hpp"
#include "boards/common/dual_sector_param_store.hpp"
#include "boards/common/hang_command.hpp"
#include "boards/common/ram_sector.hpp"
#include "boards/common/flushing_sink.hpp"
#include "boards/common/ulog_command.hpp"
#include "boards/common/startup.hpp"
#include "boards/common/systick_clock.hpp"
#include "boards/mps2-an386/can_link.hpp"
#include "boards/mps2-an386/cmsdk_uart.hpp"
#include "boards/mps2-an386/cmsdk_watchdog.hpp"
#include "boards/mps2-an386/lan9118_can_bus.hpp"
#include "boards/common/network/can_network_params.hpp"
#include "drivers/slcan/slcan_bus.hpp"
#include "firmware/app/flight_app.hpp"

#include <optional>

namespace {

constexpr uint32_t kSysclkHz = 25000000;  // AN386 SYSCLK (QEMU: the same)
constexpr uint32_t kUart0Base = 0x40004000;
constexpr uint32_t kUart1Base = 0x40005000;
constexpr uint32_t kUart2Base = 0x40006000;     // QEMU's mps2.c and the AN386 note: RX IRQ 4, TX IRQ 5
constexpr uint32_t kEthernetBase = 0x40200000;  // the LAN9118; QEMU's mps2.c: IRQ 13 on the AN386
constexpr uint32_t kEthernetIrq = 13;
constexpr uint32_t kBaud = 115200;
// As ArduPilot's: long enough for any tick and for a loaded host stalling QEMU, short enough
// that a hung vehicle is not left hanging.
constexpr uint32_t kWatchdogTimeoutMs = 2000;
// Two copies of 2 KiB (about 100 changed parameters each) in RAM kept over a warm reset.
constexpr uint32_t kParamCopyBytes = 2048;

// Each UART's rings sized for its link (a power of two each), within the image's 64 KiB of RAM.
// Console: a whole typed line (160 characters) in, the longest reply out but `param show` (`top`,
// 1.6 KB); a longer listing goes out as the line drains (under QEMU, as fast as it is written).
alignas(4) uint8_t console_rx[256];
alignas(4) uint8_t console_tx[2048];
// SLCAN: a tick's sensor frames in (~27 bytes a frame); out, one tick's setpoints and telemetry
// (SlcanBus queues 256 bytes more in front of the ring).
alignas(4) uint8_t can_rx[512];
alignas(4) uint8_t can_tx[1024];
// MAVLink: a ground station's burst in (the link drains up to 1 KiB a 50 Hz run); out, a 50 Hz
// run's frames (streams, or 8 PARAM_VALUEs of 37 bytes while a list is sent) with room to spare.
alignas(4) uint8_t mavlink_rx[512];
alignas(4) uint8_t mavlink_tx[1024];
mps2::CmsdkUart console_uart(kUart0Base, 0, 1, boards::UartMode::Console, console_rx, console_tx);
mps2::CmsdkUart can_uart(kUart1Base, 2, 3, boards::UartMode::Bytes, can_rx, can_tx);
mps2::CmsdkUart mavlink_uart(kUart2Base, 4, 5, boards::UartMode::Frames, mavlink_rx, mavlink_tx);
boards::SysTickClock systick_clock(kSysclkHz);
boards::LockstepClock lockstep_clock(systick_clock);
boards::BoardClock board_clock(systick_clock);  // SysTick, or the simulator's time in HIL lockstep
__attribute__((section(".noinit"))) alignas(4) uint8_t retained_params_a[kParamCopyBytes];
__attribute__((section(".noinit"))) alignas(4) uint8_t retained_params_b[kParamCopyBytes];
boards::RamSector<kParamCopyBytes> param_sector_a(retained_params_a);
boards::RamSector<kParamCopyBytes> param_sector_b(retained_params_b);
boards::DualSectorParamStore param_store(param_sector_a, param_sector_b);
slcan::SlcanBus can_bus(can_uart, &board_clock);
mps2::Lan9118CanBus ethernet_bus(kEthernetBase, kEthernetIrq, &board_clock);
bool on_ethernet = false;  // CAN_LINK 1 and the LAN9118 found
boards::CanStack can_stack;
mps2::CmsdkWatchdog watchdog(kSysclkHz);

const hal::Platform platform{board_clock, console_uart, param_store, "mps2-an386"};
app::FlightApp flight_app(platform);
std::optional<hal::Devices> devices;  // the CAN stack's, with the MAVLink UART
// The ULog's way out in HIL (`ulog start`): one semihosting write per full buffer. 128 bytes:
// about 5 writes a tick of ~14 us each, under 1 % of a HIL tick (measured: README, "Flight
// logs in ULog"), in the RAM the 64 KiB budget has left.
constexpr size_t kUlogBufferBytes = 128;
boards::FlushingBuffer<kUlogBufferBytes> ulog_buffer;
boards::UlogCommand ulog_command(flight_app, ulog_buffer, systick_clock);

uint32_t console_rx_overruns() { return console_uart.rx_overruns(); }
// A UART's rings: what was lost, and the most each held (to size them from a real flight).
void print_rings(core::Printer& out, const mps2::CmsdkUart& uart) {
    out.printf("  rings: receive %lu of %lu bytes at most, %lu lost; transmit %lu of %lu at most\n",
               static_cast<unsigned long>(uart.rx_ring().high_water()), static_cast<unsigned long>(uart.rx_ring().capacity()),
               static_cast<unsigned long>(uart.rx_overruns()), static_cast<unsigned long>(uart.tx_ring().high_water()),
               static_cast<unsigned long>(uart.tx_ring().capacity()));
}
void print_ethernet(core::Printer& out) {
    const mps2::Lan9118CanBus& e = ethernet_bus;
    out.printf(
        "CAN link: Ethernet (LAN9118), %lu packets in, %lu out (at most %lu of %lu frames), %lu bad, %lu of "
        "another protocol, %lu lost, %lu bad frames\n",
        static_cast<unsigned long>(e.packets_received()), static_cast<unsigned long>(e.packets_sent()),
        static_cast<unsigned long>(e.tx_high_water()),
        static_cast<unsigned long>(mps2::Lan9118CanBus::kTxRecords), static_cast<unsigned long>(e.bad_packets()),
        static_cast<unsigned long>(e.other_packets()), static_cast<unsigned long>(e.sequence_gaps()),
        static_cast<unsigned long>(e.bad_records()));
}
void print_links(core::Printer& out) {
    print_rings(out, console_uart);
    if (on_ethernet) print_ethernet(out);
    out.printf("%s: SLCAN on UART1 115200 8N1, %lu receive bytes lost, %lu bad lines, %lu overlong lines\n",
               on_ethernet ? "UART1 (unused)" : "CAN link", static_cast<unsigned long>(can_uart.rx_overruns()),
               static_cast<unsigned long>(can_bus.bad_lines()),
               static_cast<unsigned long>(can_bus.overlong_lines()));
    print_rings(out, can_uart);
    out.print("MAVLink: UART2 115200 8N1 (the `mavlink` command has its counters)\n");
    print_rings(out, mavlink_uart);
    if (board_clock.lockstep()) {
        out.printf("HIL lockstep: %lu steps, %lu time messages rejected, %lu lost to a full queue\n",
                   static_cast<unsigned long>(lockstep_clock.steps()), static_cast<unsigned long>(lockstep_clock.rejected()),
                   static_cast<unsigned long>(lockstep_clock.overruns()));
    }
}
boards::BoardStatus board_status{"mps2-an386", kSysclkHz, systick_clock,
                                 "UART0 115200 8N1", &console_rx_overruns, &print_links};

// The frames gathered for the Ethernet link go out as one packet (SLCAN sends as it goes).
void flush_can_link() {
    if (on_ethernet) ethernet_bus.flush();
}

// Free-running: one scheduler tick per SysTick, sleeping in between.
[[noreturn]] void run_on_systick() {
    uint32_t last_tick = systick_clock.ticks();
    for (;;) {
        while (systick_clock.ticks() == last_tick) cortex_m::wait_for_interrupt();
        last_tick = systick_clock.ticks();
        flight_app.tick();
        flush_can_link();
        watchdog.feed();
    }
}

// Sleeps until an interrupt, unless a packet is already waiting: checked with interrupts off,
// so one arriving between the check and the sleep still ends it (its interrupt is pending)
// instead of waiting for the next SysTick. On SLCAN the next byte ends any such wait anyway.
void wait_for_input() {
    cortex_m::InterruptLock lock;
    if (!on_ethernet || !ethernet_bus.rx_pending()) cortex_m::wait_for_interrupt();
}

// HIL lockstep: one scheduler tick per simulator time message, at that time, answered by a
// step-done message (see boards/common/lockstep_clock.hpp). The bus is
// serviced between ticks so that the time message (which arrives after its step's sensor
// messages) is seen; the I/O task inside the tick services it again. The console is polled
// between ticks too, so it answers while the simulator is paused.
[[noreturn]] void run_in_lockstep() {
    for (;;) {
        wait_for_input();  // a UART byte, a packet or SysTick
        watchdog.feed();   // waiting for the simulator is not hanging
        can_stack.io().service(board_clock.now_us());
        while (lockstep_clock.take_step()) {
            flight_app.tick();
            lockstep_clock.step_done();
        }
        flush_can_link();
        flight_app.console().poll();
    }
}

}  // namespace

extern "C" void board_systick_handler() { systick_clock.on_tick(); }
extern "C" void board_uart0_rx_handler() { console_uart.on_rx_interrupt(); }
extern "C" void board_uart0_tx_handler() { console_uart.on_tx_interrupt(); }
extern "C" void board_uart1_rx_handler() { can_uart.on_rx_interrupt(); }
extern "C" void board_uart1_tx_handler() { can_uart.on_tx_interrupt(); }
extern "C" void board_uart2_rx_handler() { mavlink_uart.on_rx_interrupt(); }
extern "C" void board_uart2_tx_handler() { mavlink_uart.on_tx_interrupt(); }
extern "C" void board_ethernet_handler() { ethernet_bus.on_interrupt(); }

void boards::panic_write(const char* text) { console_uart.write_blocking(text); }

int main() {
    const boards::ResetCause cause = boards::take_reset_cause();
    console_uart.start(kSysclkHz, kBaud);
    can_uart.start(kSysclkHz, kBaud);
    mavlink_uart.start(kSysclkHz, kBaud);
    if (cause == boards::ResetCause::Watchdog) console_uart.write_blocking("reset by the watchdog\r\n");
    boards::CanNetworkSettings network;
    boards::HilSettings hil;
    mps2::CanLinkSetting can_link;
    if (!network.add(flight_app.params()) || !hil.add(flight_app.params()) || !can_link.add(flight_app.params())) {
        boards::panic("board parameters rejected");
    }
    if (!flight_app.init()) boards::panic("flight application init failed");
    // CAN_LINK 1 without a LAN9118 stays on SLCAN, and says so.
    on_ethernet = can_link.ethernet() && ethernet_bus.start();
    if (can_link.ethernet() && !on_ethernet) console_uart.write_blocking("CAN_LINK 1: no LAN9118, CAN on SLCAN\r\n");
    hal::CanBus& bus = on_ethernet ? static_cast<hal::CanBus&>(ethernet_bus) : can_bus;
    devices.emplace(can_stack.build(bus, network.config()));
    devices->mavlink = &mavlink_uart;
    devices->mavlink_datagrams = false;  // a byte stream: frames end where their length says
    const bool lockstep = hil.lockstep();
    if (lockstep) {
        if (!lockstep_clock.attach(*can_stack.node(), hil.time_subject(), hil.done_subject())) {
            boards::panic("HIL time subscription refused");
        }
        board_clock.follow(lockstep_clock);
    }
    systick_clock.start(flight_app.base_rate_hz());  // SysTick at the scheduler's base rate
    flight_app.console().add(boards::board_command(board_status));
    flight_app.console().add(boards::reboot_command());
#ifdef DC_DEBUG_COMMANDS
    flight_app.console().add(boards::hang_command());
#endif
    // Only in lockstep, where dronecourse-hil runs QEMU with semihosting on: anywhere else a
    // semihosting call would stop the core.
    if (lockstep) flight_app.console().add(ulog_command.command());
    if (lockstep) {
        flight_app.printer().printf("HIL lockstep: one tick per time message on subject %ld, CAN on %s\n",
                                    static_cast<long>(hil.time_subject()), on_ethernet ? "Ethernet" : "SLCAN");
    }
    if (!flight_app.start(*devices)) boards::panic("flight application start failed");
    watchdog.start(kWatchdogTimeoutMs);
    if (lockstep) run_in_lockstep();
    run_on_systick();
}
