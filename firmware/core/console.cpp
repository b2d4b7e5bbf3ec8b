#include "firmware/core/console.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace core {

void SerialPrinter::write(const char* text, size_t len) {
    const uint8_t* p = reinterpret_cast<const uint8_t*>(text);
    // A UART's write() may take less than asked; a bounded number of retries keeps a full
    // transmit buffer from stalling the scheduler forever.
    for (int attempt = 0; len > 0 && attempt < 64; ++attempt) {
        size_t n = serial_.write(p, len);
        p += n;
        len -= n;
    }
}

Console::Console(hal::Serial& serial, Printer& out) : serial_(serial), out_(out) {}

bool Console::add(const ConsoleCommand& command) {
    if (command_count_ >= kMaxCommands || command.name == nullptr || command.run == nullptr) return false;
    for (size_t k = 0; k < command_count_; ++k) {
        if (std::strcmp(commands_[k].name, command.name) == 0) return false;
    }
    commands_[command_count_++] = command;
    return true;
}

void Console::poll() {
    uint8_t chunk[64];
    for (;;) {
        size_t n = serial_.read(chunk, sizeof(chunk));
        if (n == 0) return;
        for (size_t k = 0; k < n; ++k) {
            char c = static_cast<char>(chunk[k]);
            bool end = c == '\r' || c == '\n';
            if (c == '\n' && last_was_cr_) {  // CR LF is one line end
                last_was_cr_ = false;
                continue;
            }
            last_was_cr_ = c == '\r';
            if (end) {
                if (discarding_) {
                    ++errors_;
                    out_.printf("error: line longer than %u characters, ignored\n", static_cast<unsigned>(kMaxLine));
                    discarding_ = false;
                } else {
                    line_[length_] = '\0';
                    run_line(line_);
                }
                length_ = 0;
                out_.print(prompt_);
                continue;
            }
            if (discarding_) continue;
            if (c == '\b' || c == 0x7f) {
                if (length_ > 0) --length_;
                continue;
            }
            if (static_cast<unsigned char>(c) < 0x20 && c != '\t') continue;  // other control bytes
            if (length_ >= kMaxLine) {
                discarding_ = true;
                continue;
            }
            line_[length_++] = c;
        }
    }
}

void Console::execute(const char* line) {
    char copy[kMaxLine + 1];
    size_t len = std::strlen(line);
    if (len > kMaxLine) {
        ++errors_;
        out_.printf("error: line longer than %u characters, ignored\n", static_cast<unsigned>(kMaxLine));
        return;
    }
    std::memcpy(copy, line, len + 1);
    run_line(copy);
}

void Console::run_line(char* line) {
    Args args;
    char* p = line;
    while (*p != '\0') {
        while (*p == ' ' || *p == '\t') *p++ = '\0';
        if (*p == '\0') break;
        if (*p == '#') break;  // comment to end of line (init scripts)
        if (args.count == Args::kMaxWords) {
            ++errors_;
            out_.printf("error: more than %u words\n", static_cast<unsigned>(Args::kMaxWords));
            return;
        }
        args.word[args.count++] = p;
        while (*p != '\0' && *p != ' ' && *p != '\t') ++p;
    }
    if (args.count == 0) return;
    ++lines_run_;
    if (std::strcmp(args.word[0], "help") == 0) {
        print_help();
        return;
    }
    for (size_t k = 0; k < command_count_; ++k) {
        if (std::strcmp(commands_[k].name, args.word[0]) == 0) {
            if (!commands_[k].run(commands_[k].context, args, out_)) ++errors_;
            return;
        }
    }
    ++errors_;
    out_.printf("error: unknown command '%s' (type 'help')\n", args.word[0]);
}

void Console::print_help() {
    out_.printf("%-10s %s\n", "help", "list commands");
    for (size_t k = 0; k < command_count_; ++k) out_.printf("%-10s %s\n", commands_[k].name, commands_[k].usage);
}

// Own decimal parser: newlib's strtof allocates (Bigint), which a board image must not link.
// Digits are gathered exactly in an integer, then scaled once in double, so every value a user
// types with up to 19 significant digits rounds correctly to float.
bool parse_float(const char* text, float& out) {
    if (text == nullptr) return false;
    const char* p = text;
    bool negative = false;
    if (*p == '+' || *p == '-') negative = *p++ == '-';
    uint64_t mantissa = 0;
    int digits = 0;
    int exponent10 = 0;
    bool any = false;
    for (; *p >= '0' && *p <= '9'; ++p, any = true) {
        if (digits < 19) {
            mantissa = mantissa * 10 + static_cast<uint64_t>(*p - '0');
            if (mantissa != 0) ++digits;
        } else {
            ++exponent10;
        }
    }
    if (*p == '.') {
        for (++p; *p >= '0' && *p <= '9'; ++p, any = true) {
            if (digits < 19) {
                mantissa = mantissa * 10 + static_cast<uint64_t>(*p - '0');
                if (mantissa != 0) ++digits;
                --exponent10;
            }
        }
    }
    if (!any) return false;
    if (*p == 'e' || *p == 'E') {
        ++p;
        bool exp_negative = false;
        if (*p == '+' || *p == '-') exp_negative = *p++ == '-';
        if (*p < '0' || *p > '9') return false;
        int e = 0;
        for (; *p >= '0' && *p <= '9'; ++p) {
            if (e < 10000) e = e * 10 + (*p - '0');
        }
        exponent10 += exp_negative ? -e : e;
    }
    if (*p != '\0') return false;
    double value = static_cast<double>(mantissa);
    if (mantissa != 0) {
        if (exponent10 > 60 || exponent10 < -80) return false;  // far outside float anyway
        double scale = 1.0;
        int e = exponent10 < 0 ? -exponent10 : exponent10;
        for (int k = 0; k < e; ++k) scale *= 10.0;
        value = exponent10 < 0 ? value / scale : value * scale;
    }
    if (value > 3.4028234663852886e38) return false;
    float v = static_cast<float>(negative ? -value : value);
    out = v;
    return true;
}

bool parse_int(const char* text, int32_t& out) {
    if (text == nullptr || *text == '\0') return false;
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(text, &end, 0);
    if (end == text || *end != '\0' || errno == ERANGE || v < INT32_MIN || v > INT32_MAX) return false;
    out = static_cast<int32_t>(v);
    return true;
}

}  // namespace core
