#include "drivers/slcan/slcan_bus.hpp"

#include <cstring>

namespace slcan {

bool SlcanBus::queue(const char* text, size_t length) {
    flush();
    if (tx_size_ + length > kTxBufferSize) {
        return false;
    }
    for (size_t i = 0; i < length; ++i) {
        tx_[(tx_head_ + tx_size_ + i) % kTxBufferSize] = text[i];
    }
    tx_size_ += length;
    flush();
    return true;
}

void SlcanBus::flush() {
    while (tx_size_ > 0) {
        // Write the contiguous part up to the end of the ring.
        const size_t chunk = tx_head_ + tx_size_ <= kTxBufferSize ? tx_size_ : kTxBufferSize - tx_head_;
        const size_t written = serial_.write(reinterpret_cast<const uint8_t*>(tx_ + tx_head_), chunk);
        tx_head_ = (tx_head_ + written) % kTxBufferSize;
        tx_size_ -= written;
        if (written < chunk) {
            return;
        }
    }
}

bool SlcanBus::send_command(const char* command) {
    char line[16];
    const size_t n = std::strlen(command);
    if (n + 1 > sizeof line) {
        return false;
    }
    // A line for the wire, ended by CR: not a C string, so no terminating NUL.
    std::memcpy(line, command, n);  // NOLINT(bugprone-not-null-terminated-result)
    line[n] = '\r';
    return queue(line, n + 1);
}

bool SlcanBus::send(const hal::CanFrame& frame) {
    char line[kMaxLineLength + 1];
    const size_t n = encode_frame(frame, line, sizeof line);
    if (n == 0 || !queue(line, n)) {
        ++counters_.tx_dropped;
        return false;
    }
    ++counters_.tx_frames;
    return true;
}

bool SlcanBus::receive(hal::CanFrame& frame) {
    flush();
    uint8_t byte = 0;
    while (serial_.read(&byte, 1) == 1) {
        if (!assembler_.push(byte)) {
            continue;
        }
        hal::CanFrame f;
        const DecodeResult r = decode_frame(assembler_.line(), assembler_.length(), f);
        if (r == DecodeResult::Ok) {
            f.timestamp_us = clock_ != nullptr ? clock_->now_us() : 0;
            frame = f;
            ++counters_.rx_frames;
            return true;
        }
        if (r == DecodeResult::Empty || r == DecodeResult::NotAFrame) {
            ++other_lines_;
        } else {
            ++bad_lines_;
        }
    }
    return false;
}

}  // namespace slcan
