#include "firmware/core/param_set.hpp"

#include "firmware/core/log.hpp"

namespace core {

bool ParamBinding::matches(const ParamRegistry& registry, ParamHandle h, const char* name, ParamType type) {
    if (!h.valid()) {
        DC_LOG_ERROR("params", "%s is used but defined by no table (is its module initialised first?)", name);
        return false;
    }
    if (registry.def(h).type != type) {
        DC_LOG_ERROR("params", "%s is used as %s but is %s", name, type == ParamType::Float ? "a float" : "an integer",
                     type == ParamType::Float ? "an integer" : "a float");
        return false;
    }
    return true;
}

}  // namespace core
