#include "boards/mps2-an386/cmsdk_uart.hpp"

#include "boards/common/cortex_m.hpp"

namespace mps2 {

namespace {
// Register offsets and bits (DDI0479, 4.3).
constexpr uint32_t kData = 0x00;
constexpr uint32_t kState = 0x04;
constexpr uint32_t kCtrl = 0x08;
constexpr uint32_t kIntStatus = 0x0C;  // read: status; write 1: clear
constexpr uint32_t kBaudDiv = 0x10;

constexpr uint32_t kStateTxFull = 1u << 0;
constexpr uint32_t kStateRxFull = 1u << 1;
constexpr uint32_t kStateRxOverrun = 1u << 3;
constexpr uint32_t kCtrlTxEnable = 1u << 0;
constexpr uint32_t kCtrlRxEnable = 1u << 1;
constexpr uint32_t kCtrlTxIntEnable = 1u << 2;
constexpr uint32_t kCtrlRxIntEnable = 1u << 3;
constexpr uint32_t kIntTx = 1u << 0;
constexpr uint32_t kIntRx = 1u << 1;
}  // namespace

void CmsdkUart::start(uint32_t pclk_hz, uint32_t baud) {
    reg(kBaudDiv) = pclk_hz / baud;  // the divider must be at least 16
    reg(kIntStatus) = kIntTx | kIntRx;
    reg(kCtrl) = kCtrlTxEnable | kCtrlRxEnable | kCtrlTxIntEnable | kCtrlRxIntEnable;
    cortex_m::nvic_set_priority(rx_irq_, 2);
    cortex_m::nvic_set_priority(tx_irq_, 3);
    cortex_m::nvic_enable(rx_irq_);
    cortex_m::nvic_enable(tx_irq_);
}

size_t CmsdkUart::read(uint8_t* dst, size_t max_len) {
    size_t n = 0;
    while (n < max_len && rx_ring_.pop(dst[n])) ++n;
    return n;
}

size_t CmsdkUart::write(const uint8_t* src, size_t len) {
    const size_t consumed = boards::queue_transmit(tx_ring_, mode_, src, len);
    kick_transmit();
    return consumed;
}

void CmsdkUart::kick_transmit() {
    // The transmit interrupt comes when the holding register empties; an idle UART needs its
    // first byte written here. The lock keeps the handler from racing for the same byte.
    cortex_m::InterruptLock lock;
    if (tx_busy_) return;
    uint8_t c;
    if (tx_ring_.pop(c)) {
        tx_busy_ = true;
        reg(kData) = c;
    }
}

void CmsdkUart::on_tx_interrupt() {
    reg(kIntStatus) = kIntTx;
    uint8_t c;
    if (tx_ring_.pop(c)) {
        reg(kData) = c;
    } else {
        tx_busy_ = false;
    }
}

void CmsdkUart::on_rx_interrupt() {
    reg(kIntStatus) = kIntRx;
    if (reg(kState) & kStateRxOverrun) {
        ++hw_rx_overruns_;
        reg(kState) = kStateRxOverrun;  // write 1 to clear
    }
    while (reg(kState) & kStateRxFull) {
        rx_ring_.push(static_cast<uint8_t>(reg(kData)));  // a full ring counts the loss
    }
}

void CmsdkUart::write_blocking(const char* text) {
    for (; *text; ++text) {
        while (reg(kState) & kStateTxFull) {
        }
        reg(kData) = static_cast<uint8_t>(*text);
    }
}

}  // namespace mps2
