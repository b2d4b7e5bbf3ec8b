#include "firmware/core/format.hpp"

#include <cmath>
#include <cstdint>

namespace core {
namespace {

// Appends into the caller's buffer but keeps counting past its end, as vsnprintf does.
struct Sink {
    char* buffer;
    size_t size;
    size_t length = 0;

    void put(char c) {
        if (length + 1 < size) buffer[length] = c;
        ++length;
    }
    void repeat(char c, int n) {
        for (int k = 0; k < n; ++k) put(c);
    }
    // Not const although it changes no member: it writes the terminator into the caller's buffer.
    void finish() {  // NOLINT(readability-make-member-function-const)
        if (size == 0) return;
        buffer[length < size ? length : size - 1] = '\0';
    }
};

double power_of_ten(int exponent) {
    double p = 1;
    for (int k = 0; k < exponent; ++k) p *= 10;
    for (int k = 0; k > exponent; --k) p /= 10;
    return p;
}

struct Spec {
    bool left = false;
    bool zero = false;
    bool plus = false;
    bool space = false;
    int width = 0;
    int precision = -1;
};

void emit_padded(Sink& out, const Spec& spec, const char* sign, const char* digits, int digit_count,
                 int leading_zeros = 0) {
    int sign_len = sign ? 1 : 0;
    int body = sign_len + leading_zeros + digit_count;
    int pad = spec.width > body ? spec.width - body : 0;
    if (!spec.left && !spec.zero) out.repeat(' ', pad);
    if (sign) out.put(*sign);
    if (!spec.left && spec.zero) out.repeat('0', pad);
    out.repeat('0', leading_zeros);
    for (int k = 0; k < digit_count; ++k) out.put(digits[k]);
    if (spec.left) out.repeat(' ', pad);
}

void emit_unsigned(Sink& out, const Spec& spec, uint64_t value, unsigned base, bool upper, bool negative) {
    char digits[24];
    int n = 0;
    const char* table = upper ? "0123456789ABCDEF" : "0123456789abcdef";
    do {
        digits[n++] = table[value % base];
        value /= base;
    } while (value != 0);
    char reversed[24];
    for (int k = 0; k < n; ++k) reversed[k] = digits[n - 1 - k];
    const char minus = '-', plus = '+', space = ' ';
    const char* sign = negative ? &minus : spec.plus ? &plus
                                     : spec.space    ? &space
                                                     : nullptr;
    int zeros = spec.precision > n ? spec.precision - n : 0;
    Spec s = spec;
    if (spec.precision >= 0) s.zero = false;
    emit_padded(out, s, sign, reversed, n, zeros);
}

// Fixed-point rendering of a double with `precision` decimals. Exact enough for telemetry: the
// integer part goes through uint64 (values whose decimals reach 1e18 print in exponent form).
void emit_fixed(Sink& out, const Spec& spec, double value, int precision) {
    const char minus = '-', plus = '+', space = ' ';
    bool negative = value < 0 || (value == 0 && 1.0 / value < 0);
    if (negative) value = -value;
    const char* sign = negative ? &minus : spec.plus ? &plus
                                     : spec.space    ? &space
                                                     : nullptr;
    if (precision > 9) precision = 9;
    double scale = 1;
    for (int k = 0; k < precision; ++k) scale *= 10;
    double scaled = value * scale;
    uint64_t whole = static_cast<uint64_t>(std::floor(scaled + 0.5));  // scaled >= 0
    // An exact tie (2.5, 0.125 at two decimals) rounds to even, as the C library does.
    if (static_cast<double>(whole) - scaled == 0.5 && (whole & 1u) != 0) --whole;
    uint64_t int_part = whole / static_cast<uint64_t>(scale);
    uint64_t frac_part = whole % static_cast<uint64_t>(scale);
    char digits[40];
    int n = 0;
    char tmp[24];
    int t = 0;
    do {
        tmp[t++] = static_cast<char>('0' + int_part % 10);
        int_part /= 10;
    } while (int_part != 0);
    while (t > 0) digits[n++] = tmp[--t];
    if (precision > 0) {
        digits[n++] = '.';
        for (int k = precision - 1; k >= 0; --k) {
            digits[n + k] = static_cast<char>('0' + frac_part % 10);
            frac_part /= 10;
        }
        n += precision;
    }
    emit_padded(out, spec, sign, digits, n);
}

void emit_exponent(Sink& out, const Spec& spec, double value, int precision, bool upper) {
    bool negative = value < 0;
    double v = negative ? -value : value;
    int exponent = 0;
    if (v != 0) {
        while (v >= 10) {
            v /= 10;
            ++exponent;
        }
        while (v < 1) {
            v *= 10;
            --exponent;
        }
        double rounding = 0.5;
        for (int k = 0; k < precision; ++k) rounding /= 10;
        if (v + rounding >= 10) {
            v /= 10;
            ++exponent;
        }
    }
    char text[48];
    Sink mantissa{text, sizeof(text)};
    Spec plain;
    plain.plus = spec.plus;
    plain.space = spec.space;
    emit_fixed(mantissa, plain, negative ? -v : v, precision);
    mantissa.put(upper ? 'E' : 'e');
    mantissa.put(exponent < 0 ? '-' : '+');
    int e = exponent < 0 ? -exponent : exponent;
    if (e >= 100) mantissa.put(static_cast<char>('0' + e / 100));
    mantissa.put(static_cast<char>('0' + (e / 10) % 10));
    mantissa.put(static_cast<char>('0' + e % 10));
    mantissa.finish();
    int len = static_cast<int>(mantissa.length < sizeof(text) ? mantissa.length : sizeof(text) - 1);
    Spec padded = spec;
    padded.plus = padded.space = false;
    emit_padded(out, padded, nullptr, text, len);
}

void emit_float(Sink& out, const Spec& spec, double value, char conversion) {
    if (value != value) {
        emit_padded(out, Spec{spec.left, false, false, false, spec.width, -1}, nullptr, "nan", 3);
        return;
    }
    if (value > 1.7e308 || value < -1.7e308) {
        const char minus = '-';
        emit_padded(out, Spec{spec.left, false, false, false, spec.width, -1}, value < 0 ? &minus : nullptr,
                    "inf", 3);
        return;
    }
    int precision = spec.precision < 0 ? 6 : spec.precision;
    double magnitude = value < 0 ? -value : value;
    bool upper = conversion == 'E' || conversion == 'G';
    if (conversion == 'f' || conversion == 'F') {
        // The scaled value (all its decimals) must fit the uint64 emit_fixed works in: 2e17 at
        // three decimals did not (found by the console fuzzer, `dronecourse gimbal 2e17 5`).
        double scaled = magnitude;
        for (int k = 0; k < precision && k < 9; ++k) scaled *= 10;
        if (scaled >= 1e18) {
            emit_exponent(out, spec, value, precision, false);
        } else {
            emit_fixed(out, spec, value, precision);
        }
    } else if (conversion == 'e' || conversion == 'E') {
        emit_exponent(out, spec, value, precision, upper);
    } else {  // %g: P significant digits, trailing zeros dropped, as C does
        if (precision == 0) precision = 1;
        int exponent = 0;
        if (magnitude != 0) {
            for (double m = magnitude; m >= 10; m /= 10) ++exponent;
            for (double m = magnitude; m < 1; m *= 10) --exponent;
            double rounding = 0.5;
            for (int k = 0; k < precision - 1 - exponent; ++k) rounding /= 10;
            for (int k = 0; k > precision - 1 - exponent; --k) rounding *= 10;
            if (magnitude + rounding >= 10.0 * power_of_ten(exponent)) {
                ++exponent;
            }
        }
        char text[64];
        Sink body{text, sizeof(text)};
        Spec plain;
        plain.plus = spec.plus;
        plain.space = spec.space;
        if (exponent < -4 || exponent >= precision) {
            emit_exponent(body, plain, value, precision - 1, upper);
        } else {
            emit_fixed(body, plain, value, precision - 1 - exponent);
        }
        body.finish();
        // Drop zeros after the point (and the point itself) in the mantissa.
        int len = static_cast<int>(body.length < sizeof(text) ? body.length : sizeof(text) - 1);
        int exp_at = len;
        for (int k = 0; k < len; ++k) {
            if (text[k] == 'e' || text[k] == 'E') exp_at = k;
        }
        bool has_point = false;
        for (int k = 0; k < exp_at; ++k) has_point |= text[k] == '.';
        int end = exp_at;
        if (has_point) {
            while (end > 0 && text[end - 1] == '0') --end;
            if (end > 0 && text[end - 1] == '.') --end;
        }
        char out_text[64];
        int n = 0;
        for (int k = 0; k < end; ++k) out_text[n++] = text[k];
        for (int k = exp_at; k < len; ++k) out_text[n++] = text[k];
        Spec padded = spec;
        padded.plus = padded.space = false;
        emit_padded(out, padded, nullptr, out_text, n);
    }
}

}  // namespace

// buffer is written through the Sink that holds it.
int vformat(char* buffer, size_t size, const char* fmt, va_list args) {  // NOLINT(readability-non-const-parameter)
    Sink out{buffer, size};
    for (const char* p = fmt; *p != '\0'; ++p) {
        if (*p != '%') {
            out.put(*p);
            continue;
        }
        ++p;
        Spec spec;
        for (;; ++p) {
            if (*p == '-') spec.left = true;
            else if (*p == '0') spec.zero = true;
            else if (*p == '+') spec.plus = true;
            else if (*p == ' ') spec.space = true;
            else break;
        }
        if (*p == '*') {
            spec.width = va_arg(args, int);
            if (spec.width < 0) {
                spec.left = true;
                spec.width = -spec.width;
            }
            ++p;
        } else {
            while (*p >= '0' && *p <= '9') spec.width = spec.width * 10 + (*p++ - '0');
        }
        if (*p == '.') {
            ++p;
            spec.precision = 0;
            if (*p == '*') {
                spec.precision = va_arg(args, int);
                ++p;
            } else {
                while (*p >= '0' && *p <= '9') spec.precision = spec.precision * 10 + (*p++ - '0');
            }
        }
        int longness = 0;       // 0 int, 1 long, 2 long long, 3 size_t
        while (*p == 'h') ++p;  // promoted to int anyway
        if (*p == 'l') {
            longness = 1;
            ++p;
            if (*p == 'l') {
                longness = 2;
                ++p;
            }
        } else if (*p == 'z') {
            longness = 3;
            ++p;
        }
        char c = *p;
        if (c == '\0') break;
        switch (c) {
            case 'd':
            case 'i': {
                int64_t v = longness == 0 ? va_arg(args, int)
                          : longness == 1 ? va_arg(args, long)
                          : longness == 2 ? va_arg(args, long long)
                                          : static_cast<int64_t>(va_arg(args, size_t));
                uint64_t magnitude = v < 0 ? static_cast<uint64_t>(-(v + 1)) + 1 : static_cast<uint64_t>(v);
                emit_unsigned(out, spec, magnitude, 10, false, v < 0);
                break;
            }
            case 'u':
            case 'x':
            case 'X': {
                uint64_t v = longness == 0 ? va_arg(args, unsigned)
                           : longness == 1 ? va_arg(args, unsigned long)
                           : longness == 2 ? va_arg(args, unsigned long long)
                                           : va_arg(args, size_t);
                Spec s = spec;
                s.plus = s.space = false;
                emit_unsigned(out, s, v, c == 'u' ? 10 : 16, c == 'X', false);
                break;
            }
            case 'p': {
                uintptr_t v = reinterpret_cast<uintptr_t>(va_arg(args, void*));
                out.put('0');
                out.put('x');
                emit_unsigned(out, Spec{}, v, 16, false, false);
                break;
            }
            case 'c': {
                char ch = static_cast<char>(va_arg(args, int));
                emit_padded(out, Spec{spec.left, false, false, false, spec.width, -1}, nullptr, &ch, 1);
                break;
            }
            case 's': {
                const char* s = va_arg(args, const char*);
                if (s == nullptr) s = "(null)";
                int n = 0;
                while (s[n] != '\0' && (spec.precision < 0 || n < spec.precision)) ++n;
                emit_padded(out, Spec{spec.left, false, false, false, spec.width, -1}, nullptr, s, n);
                break;
            }
            case 'f':
            case 'F':
            case 'e':
            case 'E':
            case 'g':
            case 'G':
                emit_float(out, spec, va_arg(args, double), c);
                break;
            case '%':
                out.put('%');
                break;
            default:  // unknown conversion: show it rather than guess its argument
                out.put('%');
                out.put(c);
                break;
        }
    }
    out.finish();
    return static_cast<int>(out.length);
}

int format(char* buffer, size_t size, const char* fmt, ...) {
    va_list args;
    va_start(args, fmt);
    int n = vformat(buffer, size, fmt, args);
    va_end(args);
    return n;
}

}  // namespace core
