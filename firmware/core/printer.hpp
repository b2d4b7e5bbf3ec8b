#pragma once
#include <cstdarg>
#include <cstddef>

#if defined(__GNUC__)
#define DC_PRINTF_LIKE(fmt_index, first_arg) __attribute__((format(printf, fmt_index, first_arg)))
#else
#define DC_PRINTF_LIKE(fmt_index, first_arg)
#endif

namespace core {

// Text output without heap: formats into a fixed stack buffer with core::format (our own printf
// subset, so a board never links newlib's allocating float printf).
class Printer {
public:
    virtual ~Printer() = default;
    virtual void write(const char* text, size_t len) = 0;

    void print(const char* text);
    void printf(const char* fmt, ...) DC_PRINTF_LIKE(2, 3);
    void vprintf(const char* fmt, va_list args);
};

// Collects output in a caller-owned buffer, always NUL-terminated; the tail is cut when full.
class BufferPrinter : public Printer {
public:
    BufferPrinter(char* buffer, size_t capacity);
    void write(const char* text, size_t len) override;
    const char* text() const { return buffer_; }
    size_t length() const { return length_; }
    void clear();

private:
    char* buffer_;
    size_t capacity_;
    size_t length_ = 0;
};

// A printer that discards everything (logging before a console exists, benchmarks).
class NullPrinter : public Printer {
public:
    void write(const char*, size_t) override {}
};

}  // namespace core
