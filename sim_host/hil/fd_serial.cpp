#include "sim_host/hil/fd_serial.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

namespace simhil {

size_t FdSerial::read(uint8_t* dst, size_t max_len) {
    ssize_t n = ::read(fd_, dst, max_len);
    ++reads_;
    if (n <= 0) return 0;
    bytes_read_ += static_cast<uint64_t>(n);
    return static_cast<size_t>(n);
}

size_t FdSerial::write(const uint8_t* src, size_t len) {
    size_t done = 0;
    while (done < len) {
        ssize_t n = ::write(fd_, src + done, len - done);
        ++writes_;
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && errno == EAGAIN) {
            pollfd p{fd_, POLLOUT, 0};
            if (poll(&p, 1, 1000) <= 0) break;
            continue;
        }
        if (n <= 0) break;
        done += static_cast<size_t>(n);
    }
    bytes_written_ += done;
    return done;
}

bool FdSerial::wait_readable(int timeout_ms) const {
    pollfd p{fd_, POLLIN, 0};
    return poll(&p, 1, timeout_ms) > 0;
}

}  // namespace simhil
