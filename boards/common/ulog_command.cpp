#include "boards/common/ulog_command.hpp"

#include <cstring>

#include "boards/common/semihosting.hpp"

namespace boards {

namespace {

constexpr size_t kMaxKey = 24;

// A decimal of up to 9 digits (which fits a uint32_t) into out; false for anything else.
bool parse_digits(const char* s, uint32_t& out) {
    if (*s == '\0' || std::strlen(s) > 9) return false;
    uint32_t v = 0;
    for (; *s != '\0'; ++s) {
        if (*s < '0' || *s > '9') return false;
        v = v * 10 + static_cast<uint32_t>(*s - '0');
    }
    out = v;
    return true;
}

}  // namespace

core::ConsoleCommand UlogCommand::command() {
    return core::ConsoleCommand{"ulog", "ulog start FILE [KEY=VALUE]... | stop: ULog into a host file (semihosting)", &run,
                                this};
}

bool UlogCommand::write(void* context, const uint8_t* data, size_t n) {
    UlogCommand& self = *static_cast<UlogCommand*>(context);
    const uint64_t t0 = self.clock_.profile_ns();
    const bool ok = semihosting::write(self.handle_, data, n);
    self.write_ns_ += self.clock_.profile_ns() - t0;
    return ok;
}

bool UlogCommand::run(void* context, const core::Args& args, core::Printer& out) {
    UlogCommand& self = *static_cast<UlogCommand*>(context);
    if (args.count == 1) {
        self.print_counters(self.app_.logger().running() ? "running" : "stopped", out);
        return true;
    }
    if (args.count >= 3 && std::strcmp(args.word[1], "start") == 0) return self.start(args, out);
    if (args.count == 2 && std::strcmp(args.word[1], "stop") == 0) return self.stop(out);
    out.print("usage: ulog start FILE [KEY=VALUE]... | stop\n");
    return false;
}

bool UlogCommand::start(const core::Args& args, core::Printer& out) {
    if (handle_ >= 0) {
        out.print("ulog: already logging (ulog stop first)\n");
        return false;
    }
    // The information pairs are checked before anything is opened.
    for (size_t k = 3; k < args.count; ++k) {
        const char* eq = std::strchr(args.word[k], '=');
        if (eq == nullptr || eq == args.word[k] || static_cast<size_t>(eq - args.word[k]) > kMaxKey) {
            out.printf("ulog: '%s' is not KEY=VALUE (a key of 1 to %u characters)\n", args.word[k],
                       static_cast<unsigned>(kMaxKey));
            return false;
        }
    }
    handle_ = semihosting::open(args.word[2], semihosting::kModeWriteBinary);
    if (handle_ < 0) {
        out.printf("ulog: the host cannot write '%s'\n", args.word[2]);
        return false;
    }
    sink_.open(&write, this);
    write_ns_ = 0;
    core::UlogLogger& logger = app_.logger();
    bool ok = logger.start(sink_, app_.board_name());
    for (size_t k = 3; ok && k < args.count; ++k) {
        const char* eq = std::strchr(args.word[k], '=');
        char key[kMaxKey + 1] = {};
        std::memcpy(key, args.word[k], static_cast<size_t>(eq - args.word[k]));
        const char* value = eq + 1;
        uint32_t number = 0;
        ok = parse_digits(value, number) ? logger.info(key, number) : logger.info(key, value);
    }
    if (!ok) {
        logger.stop();
        sink_.close();
        semihosting::close(handle_);
        handle_ = -1;
        out.print("ulog: the logger refused to start\n");
        return false;
    }
    logger.update();
    out.printf("ulog: logging to %s\n", args.word[2]);
    return true;
}

bool UlogCommand::stop(core::Printer& out) {
    if (handle_ < 0) {
        out.print("ulog: not logging\n");
        return false;
    }
    core::UlogLogger& logger = app_.logger();
    logger.update();  // what was published since the tick's logger run
    logger.stop();
    const bool written = sink_.close();
    const bool closed = semihosting::close(handle_);
    handle_ = -1;
    print_counters(written && closed ? "stopped" : "stopped, write FAILED", out);
    return written && closed;
}

void UlogCommand::print_counters(const char* state, core::Printer& out) const {
    const core::UlogLogger& logger = app_.logger();
    out.printf("ulog: %s: %lu data messages, %lu dropped, %lu missed, %lu bytes in %lu writes of %lu us\n", state,
               static_cast<unsigned long>(logger.written()), static_cast<unsigned long>(logger.dropped()),
               static_cast<unsigned long>(logger.missed()), static_cast<unsigned long>(sink_.bytes()),
               static_cast<unsigned long>(sink_.writes()), static_cast<unsigned long>(write_ns_ / 1000));
}

}  // namespace boards
