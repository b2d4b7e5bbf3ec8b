#pragma once
#include <cstdarg>
#include <cstddef>

namespace core {

// vsnprintf subset: %d %i %u %x %X %c %s %f %e %g %p %%, flags '-', '0', '+', ' ', width, precision
// (also '*'), length modifiers h, hh, l, ll, z. Returns the length the full text would have, as
// vsnprintf does; the buffer is always NUL-terminated when size > 0.
int vformat(char* buffer, size_t size, const char* fmt, va_list args);
int format(char* buffer, size_t size, const char* fmt, ...) __attribute__((format(printf, 3, 4)));

}  // namespace core
