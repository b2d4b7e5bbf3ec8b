#include "firmware/core/printer.hpp"

#include <cstring>

#include "firmware/core/format.hpp"

namespace core {

void Printer::print(const char* text) { write(text, std::strlen(text)); }

void Printer::printf(const char* fmt, ...) {
    va_list args;
    va_start(args, fmt);
    vprintf(fmt, args);
    va_end(args);
}

void Printer::vprintf(const char* fmt, va_list args) {
    char line[256];
    int n = vformat(line, sizeof(line), fmt, args);
    if (n < 0) return;
    size_t len = static_cast<size_t>(n) < sizeof(line) ? static_cast<size_t>(n) : sizeof(line) - 1;
    write(line, len);
}

BufferPrinter::BufferPrinter(char* buffer, size_t capacity) : buffer_(buffer), capacity_(capacity) { clear(); }

void BufferPrinter::write(const char* text, size_t len) {
    if (capacity_ == 0) return;
    size_t room = capacity_ - 1 - length_;
    size_t n = len < room ? len : room;
    std::memcpy(buffer_ + length_, text, n);
    length_ += n;
    buffer_[length_] = '\0';
}

void BufferPrinter::clear() {
    length_ = 0;
    if (capacity_ > 0) buffer_[0] = '\0';
}

}  // namespace core
