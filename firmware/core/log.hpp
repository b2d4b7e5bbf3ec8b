#pragma once
#include <cstdint>

#include "firmware/core/printer.hpp"
#include "hal/clock.hpp"

namespace core {

enum class LogLevel : uint8_t { Debug = 0,
                                Info = 1,
                                Warn = 2,
                                Error = 3,
                                Off = 4 };

// A second reader of every line that passes the level, besides the console: the ULog logger,
// which records them as logged strings. line is "module: text", without the time.
class LogTap {
public:
    virtual void log_line(LogLevel level, const char* line) = 0;

protected:
    ~LogTap() = default;
};

// One process-wide log sink, like PX4_INFO: lines go to the console printer with the mission time
// and level. Before attach() messages are dropped; nothing allocates.
class Log {
public:
    static void attach(Printer* sink, const hal::Clock* clock);
    static void set_tap(LogTap* tap);  // null: none
    static LogTap* tap();
    static void set_level(LogLevel level);
    static LogLevel level();
    static void write(LogLevel level, const char* module, const char* fmt, ...) DC_PRINTF_LIKE(3, 4);
    static uint32_t count(LogLevel level);  // lines written per level, for tests and `top`
};

}  // namespace core

#define DC_LOG_DEBUG(module, ...) ::core::Log::write(::core::LogLevel::Debug, module, __VA_ARGS__)
#define DC_LOG_INFO(module, ...) ::core::Log::write(::core::LogLevel::Info, module, __VA_ARGS__)
#define DC_LOG_WARN(module, ...) ::core::Log::write(::core::LogLevel::Warn, module, __VA_ARGS__)
#define DC_LOG_ERROR(module, ...) ::core::Log::write(::core::LogLevel::Error, module, __VA_ARGS__)
