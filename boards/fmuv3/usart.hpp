#pragma once
#include <cstddef>
#include <cstdint>

#include "boards/common/byte_ring.hpp"
#include "boards/common/uart_transmit.hpp"
#include "hal/serial.hpp"

namespace fmuv3 {

// An STM32F4 USART/UART as a hal::Serial: receive-register-not-empty and transmit-empty
// interrupts feed rings, so read() and write() never wait for the line. The rings' storage is
// the board's (main.cpp), sized for each port's link; mode says how writes enter the transmit ring.
class Usart : public hal::Serial {
public:
    template <size_t RxN, size_t TxN>
    Usart(uint32_t base, uint32_t irq, boards::UartMode mode, uint8_t (&rx_storage)[RxN], uint8_t (&tx_storage)[TxN])
        : base_(base), irq_(irq), mode_(mode), rx_ring_(rx_storage), tx_ring_(tx_storage) {}

    // 8N1, oversampling by 16. The pins and the peripheral clock are the board's business.
    void start(uint32_t pclk_hz, uint32_t baud);
    size_t read(uint8_t* dst, size_t max_len) override;
    size_t write(const uint8_t* src, size_t len) override;

    void write_blocking(const char* text);  // polled, for the panic path
    void on_interrupt();

    uint32_t rx_overruns() const { return rx_ring_.overruns() + hw_overruns_; }
    const boards::ByteRing& tx_ring() const { return tx_ring_; }

    // BRR for oversampling by 16: USARTDIV = pclk / (16 baud), mantissa in bits 4-15 and the
    // fraction in sixteenths in bits 0-3, i.e. pclk / baud rounded to the nearest integer.
    static constexpr uint32_t brr(uint32_t pclk_hz, uint32_t baud) { return (pclk_hz + baud / 2) / baud; }

private:
    volatile uint32_t& reg(uint32_t offset) const {
        return *reinterpret_cast<volatile uint32_t*>(base_ + offset);
    }

    uint32_t base_;
    uint32_t irq_;
    boards::UartMode mode_;
    uint32_t hw_overruns_ = 0;
    boards::ByteRing rx_ring_;
    boards::ByteRing tx_ring_;
};

}  // namespace fmuv3
