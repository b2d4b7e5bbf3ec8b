#pragma once
#include <cstdint>

#include "firmware/app/system_params.hpp"
#include "firmware/core/builtin_commands.hpp"
#include "firmware/core/console.hpp"
#include "firmware/core/param_storage.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/core/params.hpp"
#include "firmware/core/scheduler.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/core/ulog_logger.hpp"
#include "firmware/modules/flight_stack.hpp"
#include "hal/board.hpp"

namespace app {

// The whole flight application: one object, built once by a board's main() (or the SITL's) on
// the hal::Platform it is handed. Start-up is three steps so that main() can register its
// drivers' parameters and build the drivers from them before the first tick:
//   FlightApp app(platform);
//   network.add(app.params());            // the drivers' parameters, optional
//   app.init();                           // firmware parameters + `param load` from the store
//   ... build the drivers from the loaded parameters ...
//   app.start(devices);                   // the devices, task table, banner, prompt
//   loop: app.tick() once per base period (app.base_rate_hz())
class FlightApp {
public:
    explicit FlightApp(const hal::Platform& platform);
    FlightApp(const FlightApp&) = delete;
    FlightApp& operator=(const FlightApp&) = delete;

    bool init();
    bool start(const hal::Devices& devices);
    void tick();

    core::ParamRegistry& params() { return params_; }
    core::Console& console() { return console_; }
    core::Printer& printer() { return printer_; }
    core::Scheduler& scheduler() { return scheduler_; }
    core::TopicList& topics() { return stack_.topics().list; }
    modules::FlightStack& stack() { return stack_; }
    // Idle until a host (or a board with somewhere to drain a ring) starts it on a sink.
    core::UlogLogger& logger() { return logger_; }
    const char* board_name() const { return platform_.name; }
    uint32_t base_rate_hz() const { return scheduler_.base_rate_hz(); }
    const core::ParamLoadReport& load_report() const { return load_report_; }

    // Task bodies (public so the static task table can bind them).
    void run_io();
    void run_console();
    void run_logger();

private:
    const hal::Platform platform_;
    const hal::Devices* devices_ = nullptr;
    core::SerialPrinter printer_;
    core::ParamRegistry params_;
    core::ParamStorage storage_;
    core::ParamBinding params_binding_;
    SystemParams system_;
    modules::FlightStack stack_;  // every flight topic and module
    core::UlogLogger logger_;
    core::Scheduler scheduler_;
    core::Console console_;
    core::BuiltinContext builtin_;
    core::ParamLoadReport load_report_;
    bool started_ = false;
};

}  // namespace app
