#include "firmware/core/builtin_commands.hpp"

namespace core {

bool run_listener_command(void* context, const Args& args, Printer& out) {
    BuiltinContext& c = *static_cast<BuiltinContext*>(context);
    if (args.count == 1) {
        out.printf("%-32s %10s %9s\n", "topic", "published", "rate_hz");
        for (TopicBase* t = c.topics.first(); t != nullptr; t = t->next()) {
            out.printf("%-32s %10lu %9.1f\n", t->name(), static_cast<unsigned long>(t->generation()),
                       static_cast<double>(t->rate_hz()));
        }
        return true;
    }
    TopicBase* topic = c.topics.find(args.word[1]);
    if (topic == nullptr) {
        out.printf("listener: unknown topic '%s' (type 'listener' for the list)\n", args.word[1]);
        return false;
    }
    int32_t count = 1;
    if (args.count > 2 && (!parse_int(args.word[2], count) || count < 1)) {
        out.printf("listener: N must be a positive integer, not '%s'\n", args.word[2]);
        return false;
    }
    if (topic->generation() == 0) {
        out.printf("%s: never published\n", topic->name());
        return true;
    }
    if (static_cast<size_t>(count) > topic->depth()) {
        out.printf("(%s keeps its last %u messages)\n", topic->name(), static_cast<unsigned>(topic->depth()));
    }
    topic->print_latest(out, static_cast<size_t>(count));
    return true;
}

}  // namespace core
