#include "firmware/core/log.hpp"

#include <algorithm>
#include <iterator>

#include "firmware/core/format.hpp"

namespace core {
namespace {

struct LogState {
    Printer* sink = nullptr;
    const hal::Clock* clock = nullptr;
    LogTap* taps[Log::kMaxTaps] = {};
    LogLevel level = LogLevel::Info;
    uint32_t counts[4] = {};
};

LogState& state() {
    static LogState s;
    return s;
}

const char* tag(LogLevel level) {
    switch (level) {
        case LogLevel::Debug: return "DEBUG";
        case LogLevel::Info: return "INFO";
        case LogLevel::Warn: return "WARN";
        case LogLevel::Error: return "ERROR";
        default: return "";
    }
}

}  // namespace

void Log::attach(Printer* sink, const hal::Clock* clock) {
    state().sink = sink;
    state().clock = clock;
}

void Log::set_level(LogLevel level) { state().level = level; }
bool Log::has_tap(const LogTap* tap) {
    const LogState& s = state();
    return tap != nullptr && std::any_of(std::begin(s.taps), std::end(s.taps), [tap](const LogTap* t) { return t == tap; });
}

bool Log::add_tap(LogTap* tap) {
    if (tap == nullptr) return false;
    if (has_tap(tap)) return true;
    for (LogTap*& t : state().taps) {
        if (t == nullptr) {
            t = tap;
            return true;
        }
    }
    return false;
}

void Log::remove_tap(const LogTap* tap) {
    for (LogTap*& t : state().taps)
        if (t == tap) t = nullptr;
}
LogLevel Log::level() { return state().level; }

uint32_t Log::count(LogLevel level) {
    return level < LogLevel::Off ? state().counts[static_cast<int>(level)] : 0;
}

void Log::write(LogLevel level, const char* module, const char* fmt, ...) {
    LogState& s = state();
    if (level >= LogLevel::Off) return;
    ++s.counts[static_cast<int>(level)];
    if (std::any_of(std::begin(s.taps), std::end(s.taps), [](const LogTap* t) { return t != nullptr; })) {
        char text[kTapTextSize];
        const int n = format(text, sizeof(text), "%s: ", module);
        if (n >= 0 && static_cast<size_t>(n) < sizeof(text)) {
            va_list args;
            va_start(args, fmt);
            vformat(text + n, sizeof(text) - static_cast<size_t>(n), fmt, args);
            va_end(args);
        }
        for (LogTap* t : s.taps)
            if (t != nullptr) t->line(level, text);
    }
    if (s.sink == nullptr || level < s.level) return;
    double t = s.clock ? static_cast<double>(s.clock->now_us()) * 1e-6 : 0.0;
    s.sink->printf("[%9.3f] %-5s %s: ", t, tag(level), module);
    va_list args;
    va_start(args, fmt);
    s.sink->vprintf(fmt, args);
    va_end(args);
    s.sink->write("\n", 1);
}

}  // namespace core
