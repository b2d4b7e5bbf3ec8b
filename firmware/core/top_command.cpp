#include <cstring>

#include "firmware/core/builtin_commands.hpp"

namespace core {

bool run_top_command(void* context, const Args& args, Printer& out) {
    BuiltinContext& c = *static_cast<BuiltinContext*>(context);
    if (args.count > 1) {
        if (std::strcmp(args.word[1], "reset") != 0) {
            out.printf("top: unknown argument '%s' (top [reset])\n", args.word[1]);
            return false;
        }
        c.scheduler.reset_stats();
        out.print("task statistics reset\n");
        return true;
    }
    c.scheduler.print_top(out);
    return true;
}

}  // namespace core
