#include "firmware/app/flight_app.hpp"

#include "firmware/app/task_table.hpp"
#include "firmware/core/log.hpp"
#include "firmware/modules/base_rate.hpp"

namespace app {
namespace {

// One task table for the one application object a process has.
core::TaskDef g_tasks[core::Scheduler::kMaxTasks];

}  // namespace

FlightApp::FlightApp(const hal::Platform& platform)
    : platform_(platform),
      printer_(platform.console),
      storage_(params_, platform.param_store),
      stack_(platform.clock, params_),
      logger_(stack_.topics().list, params_, platform.clock),
      scheduler_(platform.clock, modules::kBaseRateHz),
      console_(platform.console, printer_),
      builtin_{params_, storage_, stack_.topics().list, scheduler_, nullptr} {}

bool FlightApp::init() {
    core::Log::attach(&printer_, &platform_.clock);
    if (!params_binding_.add(params_, kSystemParams, system_)) return false;
    // The modules add their parameter tables before the store is read, so saved values apply.
    if (!stack_.init()) return false;
    load_report_ = storage_.load();
    if (load_report_.status == core::ParamLoadReport::Status::Loaded ||
        load_report_.status == core::ParamLoadReport::Status::Empty) {
        DC_LOG_INFO("params", "%s (%u applied, %u unknown, %u out of range)",
                    core::ParamStorage::describe(load_report_.status), load_report_.applied, load_report_.unknown,
                    load_report_.rejected);
    } else {
        DC_LOG_WARN("params", "%s", core::ParamStorage::describe(load_report_.status));
    }
    core::Log::set_level(static_cast<core::LogLevel>(params_binding_.get(system_.log_level)));
    return true;
}

bool FlightApp::start(const hal::Devices& devices) {
    devices_ = &devices;
    stack_.attach(devices);
    builtin_.can = devices.can_status;
    size_t n = build_task_table(*this, g_tasks, core::Scheduler::kMaxTasks);
    if (n == 0 || !scheduler_.set_tasks(g_tasks, n)) {
        DC_LOG_ERROR("app", "task table rejected (too many tasks or a rate above %lu Hz)",
                     static_cast<unsigned long>(scheduler_.base_rate_hz()));
        return false;
    }
    if (!core::add_builtin_commands(console_, builtin_) || !console_.add(stack_.dronecourse().console_command()) ||
        !console_.add(stack_.failsafe.console_command()) || !console_.add(stack_.mavlink.console_command())) {
        DC_LOG_ERROR("app", "console command table full");
        return false;
    }
    printer_.printf("dronecourse firmware on %s: %u tasks at %lu Hz, %u parameters, %u topics\n", platform_.name,
                    static_cast<unsigned>(n), static_cast<unsigned long>(scheduler_.base_rate_hz()),
                    static_cast<unsigned>(params_.size()), static_cast<unsigned>(stack_.topics().list.size()));
    printer_.print("nsh> ");
    started_ = true;
    return true;
}

void FlightApp::tick() {
    if (started_) scheduler_.tick();
}

void FlightApp::run_io() { devices_->io.service(platform_.clock.now_us()); }

void FlightApp::run_console() { console_.poll(); }

void FlightApp::run_logger() { logger_.update(); }

}  // namespace app
