#include <cstring>

#include "firmware/core/builtin_commands.hpp"

namespace core {

bool run_param_command(void* context, const Args& args, Printer& out) {
    BuiltinContext& c = *static_cast<BuiltinContext*>(context);
    ParamRegistry& params = c.params;
    const char* verb = args.count > 1 ? args.word[1] : "";
    if (std::strcmp(verb, "show") == 0) {
        const char* pattern = args.count > 2 ? args.word[2] : "*";
        size_t shown = 0;
        for (size_t k = 0; k < params.size(); ++k) {
            ParamHandle h = params.at(k);
            if (!param_name_matches(pattern, params.def(h).name)) continue;
            params.print(h, out);
            ++shown;
        }
        out.printf("%u of %u parameters ('*' marks a changed value)\n", static_cast<unsigned>(shown),
                   static_cast<unsigned>(params.size()));
        return true;
    }
    if (std::strcmp(verb, "set") == 0) {
        if (args.count != 4) {
            out.print("usage: param set NAME VALUE\n");
            return false;
        }
        ParamSetResult r = params.set_from_text(args.word[2], args.word[3]);
        if (r != ParamSetResult::Ok) {
            params.explain(r, args.word[2], args.word[3], out);
            return false;
        }
        params.print(params.find(args.word[2]), out);
        return true;
    }
    if (std::strcmp(verb, "reset") == 0) {
        if (args.count == 2) {
            params.reset_all();
            out.print("all parameters reset to defaults\n");
            return true;
        }
        ParamHandle h = params.find(args.word[2]);
        if (!h.valid()) {
            params.explain(ParamSetResult::UnknownName, args.word[2], "", out);
            return false;
        }
        params.reset(h);
        params.print(h, out);
        return true;
    }
    if (std::strcmp(verb, "save") == 0) {
        if (!c.storage.save()) {
            out.print("param: save failed (store too small or write error)\n");
            return false;
        }
        out.print("parameters saved\n");
        return true;
    }
    if (std::strcmp(verb, "load") == 0) {
        ParamLoadReport r = c.storage.load();
        out.printf("param load: %s; %u applied, %u unknown, %u out of range\n", ParamStorage::describe(r.status),
                   r.applied, r.unknown, r.rejected);
        return r.status == ParamLoadReport::Status::Loaded || r.status == ParamLoadReport::Status::Empty;
    }
    if (args.count == 1) {
        out.print("usage: param show [PATTERN*] | set NAME VALUE | reset [NAME] | save | load\n");
    } else {
        out.printf("param: unknown subcommand '%s' (show, set, reset, save, load)\n", verb);
    }
    return false;
}

}  // namespace core
