#include "sim_host/hal/stdio_serial.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

namespace simhal {

StdioSerial::StdioSerial() {
    saved_flags_ = fcntl(STDIN_FILENO, F_GETFL);
    if (saved_flags_ >= 0) fcntl(STDIN_FILENO, F_SETFL, saved_flags_ | O_NONBLOCK);
}

StdioSerial::~StdioSerial() {
    if (saved_flags_ >= 0) fcntl(STDIN_FILENO, F_SETFL, saved_flags_);
}

size_t StdioSerial::read(uint8_t* dst, size_t max_len) {
    ssize_t n = ::read(STDIN_FILENO, dst, max_len);
    return n > 0 ? static_cast<size_t>(n) : 0;
}

size_t StdioSerial::write(const uint8_t* src, size_t len) {
    size_t done = 0;
    while (done < len) {
        ssize_t n = ::write(STDOUT_FILENO, src + done, len - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        done += static_cast<size_t>(n);
    }
    return len;  // a closed terminal must not stall the firmware
}

size_t CapturedSerial::write(const uint8_t* src, size_t len) {
    if (echo_) std::fwrite(src, 1, len, stderr);
    tail_.append(reinterpret_cast<const char*>(src), len);
    const size_t keep = 8192;
    if (tail_.size() > 2 * keep) tail_.erase(0, tail_.size() - keep);
    return len;
}

}  // namespace simhal
