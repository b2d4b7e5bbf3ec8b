#pragma once

#include "firmware/core/console.hpp"
#include "firmware/core/param_storage.hpp"
#include "firmware/core/params.hpp"
#include "firmware/core/scheduler.hpp"
#include "firmware/core/topic.hpp"
#include "hal/can_network.hpp"

namespace core {

// What the shell's built-in commands (param, listener, top, can) work on. Lives as long as the
// console; can may be null on a vehicle without a CAN network.
struct BuiltinContext {
    ParamRegistry& params;
    ParamStorage& storage;
    TopicList& topics;
    Scheduler& scheduler;
    hal::CanNetworkStatus* can;
};

bool run_param_command(void* context, const Args& args, Printer& out);
bool run_listener_command(void* context, const Args& args, Printer& out);
bool run_top_command(void* context, const Args& args, Printer& out);
bool run_can_command(void* context, const Args& args, Printer& out);

// Registers param, listener, top and can on the console.
bool add_builtin_commands(Console& console, BuiltinContext& context);

}  // namespace core
