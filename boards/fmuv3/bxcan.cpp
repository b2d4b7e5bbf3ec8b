#include "boards/fmuv3/bxcan.hpp"

#include "boards/common/cortex_m.hpp"
#include "boards/fmuv3/stm32f4_regs.hpp"

namespace fmuv3 {

using stm32::reg;

namespace {

// CAN1 registers (RM0090 32.9).
constexpr uint32_t kBase = 0x40006400;
constexpr uint32_t kMcr = kBase + 0x000;
constexpr uint32_t kMsr = kBase + 0x004;
constexpr uint32_t kTsr = kBase + 0x008;
constexpr uint32_t kRf0r = kBase + 0x00C;
constexpr uint32_t kIer = kBase + 0x014;
constexpr uint32_t kEsr = kBase + 0x018;
constexpr uint32_t kBtr = kBase + 0x01C;
constexpr uint32_t kTxMailbox = kBase + 0x180;  // + 0x10 per mailbox: TIR, TDTR, TDLR, TDHR
constexpr uint32_t kRxFifo0 = kBase + 0x1B0;    // RIR, RDTR, RDLR, RDHR
constexpr uint32_t kFmr = kBase + 0x200;
constexpr uint32_t kFm1r = kBase + 0x204;
constexpr uint32_t kFs1r = kBase + 0x20C;
constexpr uint32_t kFfa1r = kBase + 0x214;
constexpr uint32_t kFa1r = kBase + 0x21C;
constexpr uint32_t kFilterBank0 = kBase + 0x240;  // F0R1, F0R2

constexpr uint32_t kMcrInrq = 1u << 0;
constexpr uint32_t kMcrSleep = 1u << 1;
constexpr uint32_t kMcrRflm = 1u << 3;
constexpr uint32_t kMcrAbom = 1u << 6;
constexpr uint32_t kMsrInak = 1u << 0;
constexpr uint32_t kMsrSlak = 1u << 1;
constexpr uint32_t kMsrErri = 1u << 2;
constexpr uint32_t kTsrRqcp0 = 1u << 0;
constexpr uint32_t kTsrTxok0 = 1u << 1;
constexpr uint32_t kTsrTme0 = 1u << 26;
constexpr uint32_t kRf0rFmp0Mask = 3u << 0;
constexpr uint32_t kRf0rFovr0 = 1u << 4;
constexpr uint32_t kRf0rRfom0 = 1u << 5;
constexpr uint32_t kIerTmeie = 1u << 0;
constexpr uint32_t kIerFmpie0 = 1u << 1;
constexpr uint32_t kIerFovie0 = 1u << 3;
constexpr uint32_t kIerEpvie = 1u << 9;
constexpr uint32_t kIerBofie = 1u << 10;
constexpr uint32_t kIerLecie = 1u << 11;
constexpr uint32_t kIerErrie = 1u << 15;
constexpr uint32_t kEsrBoff = 1u << 2;
constexpr uint32_t kEsrLecShift = 4;
constexpr uint32_t kEsrLecMask = 7u << 4;
constexpr uint32_t kEsrLecUnused = 7u;  // written by software to see the next update
constexpr uint32_t kFmrFinit = 1u << 0;

constexpr uint32_t kPinRx = 0;  // PD0
constexpr uint32_t kPinTx = 1;  // PD1
constexpr uint32_t kCan1Af = 9;

// Mode changes complete within a few bit times once the bus is idle (11 recessive bits); with
// no transceiver they never do. A bound instead of a hang.
constexpr uint32_t kModePolls = 1000000;

bool wait_msr(uint32_t mask, uint32_t value) {
    for (uint32_t k = 0; k < kModePolls; ++k) {
        if ((reg(kMsr) & mask) == value) return true;
    }
    return false;
}

}  // namespace

bool Bxcan::start(uint32_t apb1_hz, uint32_t bitrate, const bxcan::FilterBank& filter) {
    running_ = false;
    if (!compute_bxcan_timing(apb1_hz, bitrate, timing_)) return false;

    reg(stm32::rcc::kAhb1enr) |= stm32::rcc::kAhb1GpiodEn;
    reg(stm32::rcc::kApb1enr) |= stm32::rcc::kApb1Can1En;
    cortex_m::data_sync_barrier();
    stm32::gpio::set_alternate(stm32::gpio::kPortD, kPinRx, kCan1Af);
    stm32::gpio::set_alternate(stm32::gpio::kPortD, kPinTx, kCan1Af);

    // Leave sleep, enter initialisation mode.
    reg(kMcr) = (reg(kMcr) & ~kMcrSleep) | kMcrInrq;
    if (!wait_msr(kMsrInak | kMsrSlak, kMsrInak)) return false;
    // Automatic bus-off recovery; automatic retransmission (NART = 0); transmit order by
    // identifier (TXFP = 0); a full FIFO is locked (RFLM = 1): it keeps the frames it has and
    // discards the newest, counted as an overrun, instead of overwriting a frame of a transfer
    // already being reassembled.
    reg(kMcr) = kMcrInrq | kMcrAbom | kMcrRflm;
    reg(kBtr) = timing_.btr();

    // Filter bank 0: 32-bit identifier-mask mode into FIFO 0; every other bank off.
    reg(kFmr) |= kFmrFinit;
    reg(kFa1r) = 0;
    reg(kFm1r) &= ~1u;
    reg(kFs1r) |= 1u;
    reg(kFfa1r) &= ~1u;
    reg(kFilterBank0) = filter.fr1;
    reg(kFilterBank0 + 4) = filter.fr2;
    reg(kFa1r) = 1u;
    reg(kFmr) &= ~kFmrFinit;

    reg(kIer) = kIerTmeie | kIerFmpie0 | kIerFovie0 | kIerEpvie | kIerBofie | kIerLecie | kIerErrie;
    reg(kEsr) = kEsrLecUnused << kEsrLecShift;

    // Normal mode: the controller joins once it has seen 11 recessive bits.
    reg(kMcr) &= ~kMcrInrq;
    if (!wait_msr(kMsrInak, 0)) return false;

    const uint32_t irqs[] = {stm32::irq::kCan1Tx, stm32::irq::kCan1Rx0, stm32::irq::kCan1Sce};
    for (uint32_t irq : irqs) {
        cortex_m::nvic_set_priority(irq, 1);  // above the UART: a CAN FIFO holds only 3 frames
        cortex_m::nvic_enable(irq);
    }
    running_ = true;
    return true;
}

bool Bxcan::send(const hal::CanFrame& frame) {
    if (!running_ || (reg(kEsr) & kEsrBoff) || frame.len > 8 || frame.error() ||
        (frame.extended() ? frame.id > bxcan::kExtendedMask : frame.id > bxcan::kStandardMask)) {
        tx_dropped_ = tx_dropped_ + 1;
        return false;
    }
    if (!tx_queue_.push(frame)) {
        tx_dropped_ = tx_dropped_ + 1;
        return false;
    }
    cortex_m::InterruptLock lock;
    fill_mailboxes();
    return true;
}

void Bxcan::fill_mailboxes() {
    for (uint32_t box = 0; box < 3; ++box) {
        if ((reg(kTsr) & (kTsrTme0 << box)) == 0) continue;
        hal::CanFrame frame;
        if (!tx_queue_.pop(frame)) return;
        const bxcan::MailboxImage m = bxcan::encode(frame);
        const uint32_t base = kTxMailbox + 0x10 * box;
        reg(base + 0x4) = m.dtr;
        reg(base + 0x8) = m.dlr;
        reg(base + 0xC) = m.dhr;
        reg(base + 0x0) = m.ir | bxcan::kTxrq;  // last: the request starts the transmission
    }
}

bool Bxcan::receive(hal::CanFrame& frame) { return rx_ring_.pop(frame); }

void Bxcan::on_tx_interrupt() {
    const uint32_t tsr = reg(kTsr);
    for (uint32_t box = 0; box < 3; ++box) {
        const uint32_t shift = 8 * box;
        if (tsr & (kTsrRqcp0 << shift)) {
            if (tsr & (kTsrTxok0 << shift)) {
                tx_frames_ = tx_frames_ + 1;
                was_bus_off_ = false;  // a frame went out: the controller is back on the bus
            }
            reg(kTsr) = kTsrRqcp0 << shift;  // write 1 to clear RQCP (and TXOK, ALST, TERR)
        }
    }
    fill_mailboxes();
}

void Bxcan::on_rx0_interrupt() {
    if (reg(kRf0r) & kRf0rFovr0) {
        hw_rx_overruns_ = hw_rx_overruns_ + 1;
        reg(kRf0r) = kRf0rFovr0;
    }
    const uint64_t now = clock_.now_us();
    was_bus_off_ = false;  // receiving again: any bus-off is over
    while (reg(kRf0r) & kRf0rFmp0Mask) {
        const bxcan::MailboxImage m{reg(kRxFifo0), reg(kRxFifo0 + 4), reg(kRxFifo0 + 8), reg(kRxFifo0 + 12)};
        reg(kRf0r) = kRf0rRfom0;                                                // release the FIFO slot
        if (rx_ring_.push(bxcan::decode(m, now))) rx_frames_ = rx_frames_ + 1;  // a full ring counts itself
    }
}

void Bxcan::on_status_interrupt() {
    reg(kMsr) = kMsrErri;  // write 1 to clear
    const uint32_t esr = reg(kEsr);
    const uint32_t lec = (esr & kEsrLecMask) >> kEsrLecShift;
    if (lec != 0 && lec != kEsrLecUnused) {
        error_frames_ = error_frames_ + 1;
        reg(kEsr) = kEsrLecUnused << kEsrLecShift;
    }
    const bool bus_off = (esr & kEsrBoff) != 0;
    // ERRI is raised when a status flag gets set, not when it clears, so leaving bus-off is
    // noticed by the next successful transmission or reception instead (see above).
    if (bus_off && !was_bus_off_) bus_off_events_ = bus_off_events_ + 1;
    if (bus_off) was_bus_off_ = true;
}

hal::CanBusCounters Bxcan::counters() const {
    hal::CanBusCounters c;
    c.tx_frames = tx_frames_;
    c.rx_frames = rx_frames_;
    c.tx_dropped = tx_dropped_;
    c.rx_overruns = rx_ring_.overruns() + hw_rx_overruns_;
    c.error_frames = error_frames_;
    c.bus_off_events = bus_off_events_;
    c.bus_off = running_ && (reg(kEsr) & kEsrBoff) != 0;
    return c;
}

uint8_t Bxcan::transmit_error_count() const { return static_cast<uint8_t>(reg(kEsr) >> 16); }
uint8_t Bxcan::receive_error_count() const { return static_cast<uint8_t>(reg(kEsr) >> 24); }

}  // namespace fmuv3
