#pragma once
#include <cstdint>

#include "firmware/core/builtin_commands.hpp"
#include "firmware/core/console.hpp"
#include "firmware/core/param_storage.hpp"
#include "firmware/core/params.hpp"
#include "firmware/core/scheduler.hpp"
#include "firmware/core/topic.hpp"
#include "hal/board.hpp"

namespace boards {

// The board bring-up application: the firmware core alone (scheduler, console with the built-in
// commands, parameters with their store) on a board's hal::Board, so a board can be brought up
// and tested before the flight application runs on it. Same shape as the flight application:
// construct, init() once, tick() once per base period.
class BringupApp {
public:
    BringupApp(hal::Board& board, const char* board_name, uint32_t base_rate_hz);

    void init();
    void tick() { scheduler_.tick(); }

    core::Scheduler& scheduler() { return scheduler_; }
    core::Console& console() { return console_; }

private:
    void console_task();
    void io_task();
    void heartbeat_task();

    static constexpr size_t kTaskCount = 3;
    hal::Board& board_;
    const char* board_name_;
    core::SerialPrinter printer_;
    core::ParamRegistry params_;
    core::ParamStorage storage_;
    core::TopicList topics_;
    core::Scheduler scheduler_;
    core::Console console_;
    core::BuiltinContext builtin_;
    core::TaskDef tasks_[kTaskCount] = {};
    core::ParamInt heartbeat_period_s_;
    uint32_t heartbeats_ = 0;
};

}  // namespace boards
