#pragma once
#include <cstddef>
#include <cstdint>

#include "boards/common/spsc_ring.hpp"
#include "hal/serial.hpp"

namespace mps2 {

// The Arm CMSDK APB UART (Cortex-M System Design Kit TRM, DDI0479), as on the MPS2 AN386 and in
// QEMU's model of it: one-byte transmit and receive buffers, so both directions go through
// interrupt-fed rings and the firmware never waits for the line.
class CmsdkUart : public hal::Serial {
public:
    static constexpr uint32_t kRxRingSize = 512;
    static constexpr uint32_t kTxRingSize = 4096;

    // translate_newlines: send "\n" as "\r\n", as a serial terminal expects (console only;
    // never for a binary or SLCAN link).
    CmsdkUart(uint32_t base, uint32_t rx_irq, uint32_t tx_irq, bool translate_newlines);

    void start(uint32_t pclk_hz, uint32_t baud);
    size_t read(uint8_t* dst, size_t max_len) override;
    size_t write(const uint8_t* src, size_t len) override;

    // Polled output with interrupts off, for the panic path.
    void write_blocking(const char* text);

    // From the UART's interrupt handlers.
    void on_rx_interrupt();
    void on_tx_interrupt();

    uint32_t rx_overruns() const { return rx_ring_.overruns() + hw_rx_overruns_; }

private:
    void kick_transmit();
    volatile uint32_t& reg(uint32_t offset) const {
        return *reinterpret_cast<volatile uint32_t*>(base_ + offset);
    }

    uint32_t base_;
    uint32_t rx_irq_;
    uint32_t tx_irq_;
    bool translate_newlines_;
    volatile bool tx_busy_ = false;
    uint32_t hw_rx_overruns_ = 0;
    boards::SpscRing<uint8_t, kRxRingSize> rx_ring_;
    boards::SpscRing<uint8_t, kTxRingSize> tx_ring_;
};

}  // namespace mps2
