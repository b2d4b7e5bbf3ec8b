#pragma once
#include <string>

#include "fakes.hpp"
#include "firmware/core/builtin_commands.hpp"
#include "firmware/core/console.hpp"
#include "firmware/core/param_storage.hpp"
#include "firmware/core/params.hpp"
#include "firmware/core/scheduler.hpp"
#include "firmware/core/topic.hpp"

// What the console tests type into: the console on a fake serial port with the built-in commands'
// context (a parameter registry on a RAM store, a topic list, a 250 Hz scheduler, no CAN network
// until a test gives it one).
struct ShellFixture {
    FakeSerial serial;
    core::SerialPrinter printer{serial};
    core::Console console{serial, printer};
    FakeClock clock;
    core::ParamRegistry params;
    RamParamStore store;
    core::ParamStorage storage{params, store};
    core::TopicList topics;
    core::Scheduler scheduler{clock, 250};
    core::BuiltinContext builtin{params, storage, topics, scheduler, nullptr};

    // Types text exactly as given (no line end added) and returns what the console answered.
    std::string type_text(const std::string& text) {
        serial.output.clear();
        serial.input += text;
        console.poll();
        return serial.output;
    }
};
