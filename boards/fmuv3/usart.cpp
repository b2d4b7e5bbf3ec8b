#include "boards/fmuv3/usart.hpp"

#include "boards/common/cortex_m.hpp"
#include "boards/fmuv3/stm32f4_regs.hpp"

namespace fmuv3 {

using namespace stm32::usart;

void Usart::start(uint32_t pclk_hz, uint32_t baud) {
    reg(kCr1) = 0;
    reg(kBrr) = brr(pclk_hz, baud);
    reg(kCr2) = 0;  // 1 stop bit
    reg(kCr3) = 0;  // no flow control, no DMA
    reg(kCr1) = kCr1Ue | kCr1Te | kCr1Re | kCr1Rxneie;
    cortex_m::nvic_set_priority(irq_, 3);
    cortex_m::nvic_enable(irq_);
}

size_t Usart::read(uint8_t* dst, size_t max_len) {
    size_t n = 0;
    while (n < max_len && rx_ring_.pop(dst[n])) ++n;
    return n;
}

size_t Usart::write(const uint8_t* src, size_t len) {
    const size_t consumed = boards::queue_transmit(tx_ring_, mode_, src, len);
    if (consumed > 0) {
        cortex_m::InterruptLock lock;  // read-modify-write shared with the handler
        reg(kCr1) |= kCr1Txeie;
    }
    return consumed;
}

void Usart::on_interrupt() {
    const uint32_t sr = reg(kSr);
    if (sr & (kSrRxne | kSrOre)) {
        // Reading SR then DR clears both RXNE and an overrun.
        const uint8_t c = static_cast<uint8_t>(reg(kDr));
        if (sr & kSrOre) ++hw_overruns_;
        rx_ring_.push(c);
    }
    if ((sr & kSrTxe) && (reg(kCr1) & kCr1Txeie)) {
        uint8_t c;
        if (tx_ring_.pop(c)) {
            reg(kDr) = c;
        } else {
            reg(kCr1) &= ~kCr1Txeie;
        }
    }
}

void Usart::write_blocking(const char* text) {
    for (; *text; ++text) {
        while ((reg(kSr) & kSrTxe) == 0) {
        }
        reg(kDr) = static_cast<uint8_t>(*text);
    }
}

}  // namespace fmuv3
