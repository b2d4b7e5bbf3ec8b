#include "firmware/core/builtin_commands.hpp"

namespace core {

bool add_builtin_commands(Console& console, BuiltinContext& context) {
    bool ok = true;
    ok &= console.add({"param", "param show [PATTERN*] | set NAME VALUE | reset [NAME] | save | load", &run_param_command,
                       &context});
    ok &= console.add({"listener", "listener [TOPIC [N]]: list topics, or print the latest N messages", &run_listener_command,
                       &context});
    ok &= console.add({"top", "top [reset]: per-task rate, time, overruns and slips", &run_top_command, &context});
    ok &= console.add({"can", "can: bus counters, node table, ports", &run_can_command, &context});
    return ok;
}

}  // namespace core
