#pragma once
#include <cstddef>
#include <cstdint>

namespace hal {

// A byte stream: the console UART on a board, stdin/stdout in SITL. Both calls never block:
// read() returns what is available now, write() what fits now.
class Serial {
public:
    virtual ~Serial() = default;
    virtual size_t read(uint8_t* dst, size_t max_len) = 0;
    virtual size_t write(const uint8_t* src, size_t len) = 0;
};

}  // namespace hal
