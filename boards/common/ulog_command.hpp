#pragma once
#include <cstdint>

#include "boards/common/flushing_sink.hpp"
#include "firmware/app/flight_app.hpp"
#include "firmware/core/console.hpp"
#include "hal/clock.hpp"

namespace boards {

// `ulog start FILE [KEY=VALUE]...`, `ulog stop`, `ulog`: the firmware's ULog written into a file
// of the host that runs the emulator, through semihosting, as dronecourse-hil --ulog asks for
// it. The logger serialises into the sink's buffer inside the tick; each full buffer is one
// semihosting write, synchronous, so nothing waits in RAM and nothing is dropped.
//   start: opens FILE on the host (relative to the emulator's directory), starts the logger with
//          each KEY=VALUE as an information message (all digits: uint32_t, else a string) and
//          writes the definitions at once, so that the lines of the commands that follow (the
//          mission's start) are logged;
//   stop:  logs what was published since the last tick, flushes and closes the file, and says
//          how many messages were written, dropped and missed;
//   ulog:  the same counters while it runs.
// The counters include the time spent in the writes (by the profiling clock; under QEMU the
// host's time, as its SysTick follows the host clock), which is what the channel costs.
// Semihosting stops a core that has no debugger or emulator behind it, so a board registers
// this command only where its host enabled semihosting (the QEMU board in HIL lockstep, which
// only dronecourse-hil sets up); nothing else on the board reaches a semihosting call.
class UlogCommand {
public:
    UlogCommand(app::FlightApp& app, FlushingSink& sink, const hal::Clock& profile_clock)
        : app_(app), sink_(sink), clock_(profile_clock) {}
    UlogCommand(const UlogCommand&) = delete;
    UlogCommand& operator=(const UlogCommand&) = delete;

    core::ConsoleCommand command();

private:
    static bool run(void* context, const core::Args& args, core::Printer& out);
    static bool write(void* context, const uint8_t* data, size_t n);
    bool start(const core::Args& args, core::Printer& out);
    bool stop(core::Printer& out);
    void print_counters(const char* state, core::Printer& out) const;

    app::FlightApp& app_;
    FlushingSink& sink_;
    const hal::Clock& clock_;
    int32_t handle_ = -1;
    uint64_t write_ns_ = 0;  // in semihosting writes since the start
};

}  // namespace boards
