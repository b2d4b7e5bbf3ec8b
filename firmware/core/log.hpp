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

// Sees every log line as it is written, whatever the console's level, with its level and the
// text "module: message" (cut at Log::kTapTextSize - 1 characters): the ULog logger's logged
// strings, the MAVLink link's STATUSTEXT. Each tap applies its own level.
class LogTap {
public:
    virtual ~LogTap() = default;
    virtual void line(LogLevel level, const char* text) = 0;
};

// One process-wide log sink, like PX4_INFO: lines go to the console printer with the mission time
// and level. Before attach() messages are dropped; nothing allocates.
class Log {
public:
    static void attach(Printer* sink, const hal::Clock* clock);
    static void set_level(LogLevel level);
    // Up to kMaxTaps readers besides the console; a line is formatted for them only while one is
    // set. add_tap is false when all are taken (or tap is null); adding one twice adds it once.
    static constexpr int kMaxTaps = 2;
    static constexpr size_t kTapTextSize = 160;
    static bool add_tap(LogTap* tap);
    static void remove_tap(const LogTap* tap);
    static bool has_tap(const LogTap* tap);
    static LogLevel level();
    static void write(LogLevel level, const char* module, const char* fmt, ...) DC_PRINTF_LIKE(3, 4);
    static uint32_t count(LogLevel level);  // lines written per level, for tests and `top`
};

}  // namespace core

#define DC_LOG_DEBUG(module, ...) ::core::Log::write(::core::LogLevel::Debug, module, __VA_ARGS__)
#define DC_LOG_INFO(module, ...) ::core::Log::write(::core::LogLevel::Info, module, __VA_ARGS__)
#define DC_LOG_WARN(module, ...) ::core::Log::write(::core::LogLevel::Warn, module, __VA_ARGS__)
#define DC_LOG_ERROR(module, ...) ::core::Log::write(::core::LogLevel::Error, module, __VA_ARGS__)
