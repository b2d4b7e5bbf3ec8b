#pragma once
#include "hal/serial.hpp"

namespace simhil {

// hal::Serial over a non-blocking file descriptor (the TCP link to the board's UART1).
class FdSerial : public hal::Serial {
public:
    explicit FdSerial(int fd) : fd_(fd) {}
    size_t read(uint8_t* dst, size_t max_len) override;
    size_t write(const uint8_t* src, size_t len) override;
    // Blocks up to timeout_ms for input; false on timeout.
    bool wait_readable(int timeout_ms) const;

private:
    int fd_;
};

}  // namespace simhil
