#include "boards/common/bringup_app.hpp"

#include "boards/common/startup.hpp"
#include "firmware/core/log.hpp"

namespace boards {

namespace {

const core::ParamDef kBoardParams[] = {
    {"CON_HEARTBEAT_S", core::ParamType::Int32, 0.f, 0.f, 3600.f, "s",
     "period of the console heartbeat line, 0 = off"},
};

}  // namespace

BringupApp::BringupApp(hal::Board& board, const char* board_name, uint32_t base_rate_hz)
    : board_(board),
      board_name_(board_name),
      printer_(board.console),
      storage_(params_, board.param_store),
      scheduler_(board.clock, base_rate_hz),
      console_(board.console, printer_),
      builtin_{params_, storage_, topics_, scheduler_, board.can_status} {}

void BringupApp::init() {
    core::Log::attach(&printer_, &board_.clock);
    printer_.printf("\ndronecourse %s: firmware core bring-up, scheduler at %u Hz\n", board_name_,
                    static_cast<unsigned>(scheduler_.base_rate_hz()));

    if (!params_.add(kBoardParams, sizeof(kBoardParams) / sizeof(kBoardParams[0]))) {
        panic("board parameter table rejected");
    }
    const core::ParamLoadReport report = storage_.load();
    printer_.printf("params: %s (%u applied)\n", core::ParamStorage::describe(report.status),
                    static_cast<unsigned>(report.applied));
    heartbeat_period_s_ = core::ParamInt(params_, "CON_HEARTBEAT_S");

    if (!core::add_builtin_commands(console_, builtin_)) panic("console commands rejected");

    const core::TaskDef tasks[kTaskCount] = {
        DC_TASK("io", *this, &BringupApp::io_task, 250, 200),
        DC_TASK("console", *this, &BringupApp::console_task, 50, 2000),
        DC_TASK("heartbeat", *this, &BringupApp::heartbeat_task, 1, 200),
    };
    for (size_t k = 0; k < kTaskCount; ++k) tasks_[k] = tasks[k];
    if (!scheduler_.set_tasks(tasks_, kTaskCount)) panic("task table rejected");
    printer_.print("type 'help' for commands\nnsh> ");
}

void BringupApp::console_task() { console_.poll(); }

void BringupApp::io_task() { board_.io.service(board_.clock.now_us()); }

void BringupApp::heartbeat_task() {
    // The task runs at 1 Hz: print every period-th run (counting runs, not comparing times,
    // keeps the run-time jitter of a 1 Hz task from skipping a line).
    ++heartbeats_;
    const int32_t period_s = heartbeat_period_s_.get();
    if (period_s <= 0 || heartbeats_ % static_cast<uint32_t>(period_s) != 0) return;
    const uint64_t now = board_.clock.now_us();
    printer_.printf("heartbeat %lu: uptime %lu s, stack high water %u of %u bytes\n",
                    static_cast<unsigned long>(heartbeats_), static_cast<unsigned long>(now / 1000000u),
                    static_cast<unsigned>(stack_high_water_bytes()), static_cast<unsigned>(stack_size_bytes()));
}

}  // namespace boards
