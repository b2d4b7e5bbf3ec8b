#pragma once
#include <cstddef>
#include <cstdint>

#include "drivers/slcan/slcan_codec.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/serial.hpp"

namespace slcan {

// hal::CanBus over a byte stream carrying SLCAN lines (the QEMU board's CAN link over a UART).
// Frames are written whole or not at all: a line that does not fit the transmit buffer is
// refused (tx_dropped), never split, so the peer never sees half a frame. Received lines that
// are not frames (adapter replies, commands) are skipped; malformed ones are counted.
class SlcanBus : public hal::CanBus {
public:
    static constexpr size_t kTxBufferSize = 256;

    // clock stamps received frames; may be null (timestamps stay 0).
    explicit SlcanBus(hal::Serial& serial, const hal::Clock* clock = nullptr) : serial_(serial), clock_(clock) {}

    // Sends a command line such as "S8" or "O" ('\r' appended) to an adapter.
    bool send_command(const char* command);

    bool send(const hal::CanFrame& frame) override;
    bool receive(hal::CanFrame& frame) override;
    hal::CanBusCounters counters() const override { return counters_; }

    uint32_t bad_lines() const { return bad_lines_; }
    uint32_t other_lines() const { return other_lines_; }
    uint32_t overlong_lines() const { return assembler_.overlong_lines(); }
    // Pushes buffered output to the serial port; send() and receive() call it too.
    void flush();

private:
    bool queue(const char* text, size_t length);

    hal::Serial& serial_;
    const hal::Clock* clock_;
    LineAssembler assembler_;
    char tx_[kTxBufferSize] = {};
    size_t tx_head_ = 0;
    size_t tx_size_ = 0;
    hal::CanBusCounters counters_;
    uint32_t bad_lines_ = 0;
    uint32_t other_lines_ = 0;
};

}  // namespace slcan
