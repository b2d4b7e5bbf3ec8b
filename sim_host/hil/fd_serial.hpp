#pragma once
#include <cstdint>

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

    // What crossed the descriptor, and in how many read() / write() calls (empty reads too).
    uint64_t bytes_read() const { return bytes_read_; }
    uint64_t bytes_written() const { return bytes_written_; }
    uint64_t reads() const { return reads_; }
    uint64_t writes() const { return writes_; }
    void reset_counters() { bytes_read_ = bytes_written_ = reads_ = writes_ = 0; }

private:
    int fd_;
    uint64_t bytes_read_ = 0;
    uint64_t bytes_written_ = 0;
    uint64_t reads_ = 0;
    uint64_t writes_ = 0;
};

}  // namespace simhil
