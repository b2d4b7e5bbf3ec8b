#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/core/params.hpp"

namespace modules {

// What every module does with its static parameter table: add it once, find the handles once,
// and notice changes by the registry's generation counter.
class ParamTable {
public:
    template <size_t N>
    bool add(core::ParamRegistry& registry, const core::ParamDef (&defs)[N], core::ParamHandle (&handles)[N]) {
        registry_ = &registry;
        if (!registry.add(defs, N)) return false;
        for (size_t i = 0; i < N; ++i) {
            handles[i] = registry.find(defs[i].name);
            if (!handles[i].valid()) return false;
        }
        seen_ = 0;
        return true;
    }
    // True once after every accepted parameter change (and on the first call).
    bool changed() {
        if (registry_ == nullptr || registry_->generation() == seen_) return false;
        seen_ = registry_->generation();
        return true;
    }
    float f(core::ParamHandle h) const { return registry_->get_float(h); }
    int32_t i(core::ParamHandle h) const { return registry_->get_int(h); }

private:
    core::ParamRegistry* registry_ = nullptr;
    uint32_t seen_ = 0;
};

}  // namespace modules
