#pragma once
#include <algorithm>
#include <cstddef>
#include <iterator>
#include <cstdint>

#include "firmware/core/params.hpp"

namespace core {

// A parameter as a named member of a module's parameter set: the handle of its slot in the
// registry, typed so that a read gives the parameter's own type. Two bytes, like the bare handle.
struct FloatParam {
    ParamHandle handle;
};
struct IntParam {
    ParamHandle handle;
};

// One row of a module's parameter table: the definition and the member of Set it binds. A table
// of these lives in flash and ties each name to its member once, so a module reads
// `params_.get(p_.gain)`, never a position in an array nor a name.
template <class Set>
struct ParamField {
    ParamDef def;
    FloatParam Set::*float_member;
    IntParam Set::*int_member;
};

template <class Set>
constexpr ParamField<Set> param(FloatParam Set::*member, const char* name, float default_value, float min_value,
                                float max_value, const char* unit, const char* description) {
    return {{name, ParamType::Float, default_value, min_value, max_value, unit, description}, member, nullptr};
}

template <class Set>
constexpr ParamField<Set> param(IntParam Set::*member, const char* name, float default_value, float min_value,
                                float max_value, const char* unit, const char* description) {
    return {{name, ParamType::Int32, default_value, min_value, max_value, unit, description}, nullptr, member};
}

// A parameter another table defines, read by this set (the follower uses the position
// controller's gain). Bound by name once, at init, where a missing name is an error naming it.
template <class Set>
struct ParamUse {
    const char* name;
    FloatParam Set::*float_member;
    IntParam Set::*int_member;
};

template <class Set>
constexpr ParamUse<Set> uses(FloatParam Set::*member, const char* name) {
    return {name, member, nullptr};
}

template <class Set>
constexpr ParamUse<Set> uses(IntParam Set::*member, const char* name) {
    return {name, nullptr, member};
}

// What a module does with its parameter set: adds its table to the registry and binds every
// member (init), binds what it uses of other tables, reads typed values, and notices changes by
// the registry's generation counter. Every failure is logged with the parameter's name.
class ParamBinding {
public:
    template <class Set, size_t N>
    bool add(ParamRegistry& registry, const ParamField<Set> (&fields)[N], Set& set) {
        registry_ = &registry;
        seen_ = 0;
        if (!registry.add(&fields[0].def, N, sizeof(ParamField<Set>))) return false;
        for (const ParamField<Set>& f : fields) {
            const ParamHandle h = registry.find(f.def.name);
            if (f.float_member != nullptr) (set.*f.float_member).handle = h;
            if (f.int_member != nullptr) (set.*f.int_member).handle = h;
        }
        return true;
    }

    template <class Set, size_t N>
    bool use(ParamRegistry& registry, const ParamUse<Set> (&others)[N], Set& set) {
        registry_ = &registry;
        // Stops at the first one missing (its name logged by matches()).
        return std::all_of(std::begin(others), std::end(others),
                           [&](const ParamUse<Set>& u) { return bind(registry, u, set); });
    }

    // True once after every accepted parameter change (and on the first call).
    bool changed() {
        if (registry_ == nullptr || registry_->generation() == seen_) return false;
        seen_ = registry_->generation();
        return true;
    }

    float get(FloatParam p) const { return registry_->get_float(p.handle); }
    int32_t get(IntParam p) const { return registry_->get_int(p.handle); }

private:
    // Logs why a used parameter cannot be bound: absent, or of the other type.
    static bool matches(const ParamRegistry& registry, ParamHandle h, const char* name, ParamType type);
    template <class Set>
    static bool bind(const ParamRegistry& registry, const ParamUse<Set>& u, Set& set) {
        const ParamHandle h = registry.find(u.name);
        if (!matches(registry, h, u.name, u.float_member != nullptr ? ParamType::Float : ParamType::Int32)) return false;
        if (u.float_member != nullptr) (set.*u.float_member).handle = h;
        if (u.int_member != nullptr) (set.*u.int_member).handle = h;
        return true;
    }

    const ParamRegistry* registry_ = nullptr;
    uint32_t seen_ = 0;
};

}  // namespace core
