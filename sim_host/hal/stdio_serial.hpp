#pragma once
#include <string>

#include "hal/serial.hpp"

namespace simhal {

// The console on the host's terminal: non-blocking reads from stdin, writes to stdout.
class StdioSerial : public hal::Serial {
public:
    StdioSerial();
    ~StdioSerial() override;
    size_t read(uint8_t* dst, size_t max_len) override;
    size_t write(const uint8_t* src, size_t len) override;

private:
    int saved_flags_ = -1;
};

// Headless runs: no input; output kept (or forwarded to stderr with --verbose) so that a failed
// mission's report can include what the firmware said.
class CapturedSerial : public hal::Serial {
public:
    explicit CapturedSerial(bool echo_to_stderr) : echo_(echo_to_stderr) {}
    size_t read(uint8_t*, size_t) override { return 0; }
    size_t write(const uint8_t* src, size_t len) override;
    // The last lines written, for a failure report.
    const std::string& tail() const { return tail_; }

private:
    bool echo_;
    std::string tail_;
};

}  // namespace simhal
