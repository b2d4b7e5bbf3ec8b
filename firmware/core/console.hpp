#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/core/printer.hpp"
#include "hal/serial.hpp"

namespace core {

// A command line split into words, in place, in the console's own buffer.
struct Args {
    static constexpr size_t kMaxWords = 12;
    const char* word[kMaxWords] = {};
    size_t count = 0;
};

struct ConsoleCommand {
    const char* name;
    const char* usage;  // one line for `help`
    // Returns false when it printed a usage error, so the console counts it.
    bool (*run)(void* context, const Args& args, Printer& out);
    void* context;
};

// Writes console output to a hal::Serial.
class SerialPrinter : public Printer {
public:
    explicit SerialPrinter(hal::Serial& serial) : serial_(serial) {}
    void write(const char* text, size_t len) override;

private:
    hal::Serial& serial_;
};

// A line shell with fixed buffers. poll() reads what the serial has, runs each complete line
// (CR, LF or both end it) and prints the prompt. Errors are one line each: unknown command,
// overlong line (the whole line is discarded up to its end), too many words.
class Console {
public:
    static constexpr size_t kMaxLine = 160;
    static constexpr size_t kMaxCommands = 24;

    Console(hal::Serial& serial, Printer& out);

    bool add(const ConsoleCommand& command);
    void poll();
    // Runs one line as if typed (init scripts, tests). The line is copied first.
    void execute(const char* line);

    uint32_t lines_run() const { return lines_run_; }
    uint32_t errors() const { return errors_; }
    void set_prompt(const char* prompt) { prompt_ = prompt; }
    void print_help();

private:
    void run_line(char* line);
    hal::Serial& serial_;
    Printer& out_;
    ConsoleCommand commands_[kMaxCommands] = {};
    size_t command_count_ = 0;
    char line_[kMaxLine + 1] = {};
    size_t length_ = 0;
    bool discarding_ = false;
    bool last_was_cr_ = false;
    const char* prompt_ = "nsh> ";
    uint32_t lines_run_ = 0;
    uint32_t errors_ = 0;
};

// Strict number parsing for console words: the whole word must be a number.
bool parse_float(const char* text, float& out);
bool parse_int(const char* text, int32_t& out);

}  // namespace core
