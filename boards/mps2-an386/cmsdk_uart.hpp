#pragma once
#include <cstddef>
#include <cstdint>

#include "boards/common/byte_ring.hpp"
#include "boards/common/uart_transmit.hpp"
#include "hal/serial.hpp"

namespace mps2 {

// The Arm CMSDK APB UART (Cortex-M System Design Kit TRM, DDI0479), as on the MPS2 AN386 and in
// QEMU's model of it: one-byte transmit and receive buffers, so both directions go through
// interrupt-fed rings and the firmware never waits for the line. The rings' storage is the
// board's (main.cpp), sized for each UART's link; mode says how writes enter the transmit ring.
class CmsdkUart : public hal::Serial {
public:
    template <size_t RxN, size_t TxN>
    CmsdkUart(uint32_t base, uint32_t rx_irq, uint32_t tx_irq, boards::UartMode mode, uint8_t (&rx_storage)[RxN],
              uint8_t (&tx_storage)[TxN])
        : base_(base), rx_irq_(rx_irq), tx_irq_(tx_irq), mode_(mode), rx_ring_(rx_storage), tx_ring_(tx_storage) {}

    void start(uint32_t pclk_hz, uint32_t baud);
    size_t read(uint8_t* dst, size_t max_len) override;
    size_t write(const uint8_t* src, size_t len) override;

    // Polled output with interrupts off, for the panic path.
    void write_blocking(const char* text);

    // From the UART's interrupt handlers.
    void on_rx_interrupt();
    void on_tx_interrupt();

    uint32_t rx_overruns() const { return rx_ring_.overruns() + hw_rx_overruns_; }
    const boards::ByteRing& rx_ring() const { return rx_ring_; }
    const boards::ByteRing& tx_ring() const { return tx_ring_; }

private:
    void kick_transmit();
    volatile uint32_t& reg(uint32_t offset) const {
        return *reinterpret_cast<volatile uint32_t*>(base_ + offset);
    }

    uint32_t base_;
    uint32_t rx_irq_;
    uint32_t tx_irq_;
    boards::UartMode mode_;
    volatile bool tx_busy_ = false;
    uint32_t hw_rx_overruns_ = 0;
    boards::ByteRing rx_ring_;
    boards::ByteRing tx_ring_;
};

}  // namespace mps2
