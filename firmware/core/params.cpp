#include "firmware/core/params.hpp"

#include <cmath>
#include <cstring>

#include "firmware/core/console.hpp"
#include "firmware/core/log.hpp"

namespace core {
namespace {

bool is_integral(float v) { return std::isfinite(v) && std::floor(v) == v; }

uint32_t float_bits(float v) {
    uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof(bits));
    return bits;
}

}  // namespace

bool ParamRegistry::add(const ParamDef* defs, size_t count, size_t stride) {
    const auto row = [defs, stride](size_t k) -> const ParamDef& {
        // Rows are whole objects laid out stride bytes apart, each with a ParamDef at its start.
        const void* at = static_cast<const unsigned char*>(static_cast<const void*>(defs)) + k * stride;
        return *static_cast<const ParamDef*>(at);
    };
    if (size_ + count > kCapacity) {
        DC_LOG_ERROR("params", "table of %u refused: the registry holds at most %u", static_cast<unsigned>(count),
                     static_cast<unsigned>(kCapacity));
        return false;
    }
    for (size_t k = 0; k < count; ++k) {
        const ParamDef& d = row(k);
        size_t len = d.name ? std::strlen(d.name) : 0;
        const char* why = nullptr;
        if (len == 0 || len > kMaxNameLength) {
            why = "name empty or longer than 16 characters";
        } else if (find(d.name).valid()) {
            why = "name already defined";
        } else if (!(d.min_value <= d.default_value && d.default_value <= d.max_value)) {
            why = "default outside its range";
        } else if (d.type == ParamType::Int32 && !is_integral(d.default_value)) {
            why = "integer with a fractional default";
        }
        for (size_t j = 0; j < k && why == nullptr; ++j) {
            if (std::strcmp(row(j).name, d.name) == 0) why = "name twice in its table";
        }
        if (why != nullptr) {
            DC_LOG_ERROR("params", "%s refused: %s", d.name ? d.name : "(null)", why);
            return false;
        }
    }
    for (size_t k = 0; k < count; ++k) {
        defs_[size_] = &row(k);
        reset(ParamHandle{static_cast<uint16_t>(size_)});
        ++size_;
    }
    ++generation_;
    last_changed_ = ParamHandle{};  // a table added: more than one parameter is new
    return true;
}

ParamHandle ParamRegistry::find(const char* name) const {
    if (name == nullptr) return {};
    for (size_t k = 0; k < size_; ++k) {
        if (std::strcmp(defs_[k]->name, name) == 0) return ParamHandle{static_cast<uint16_t>(k)};
    }
    return {};
}

float ParamRegistry::get_float(ParamHandle h) const {
    if (!h.valid() || h.index >= size_) return 0.f;
    return defs_[h.index]->type == ParamType::Float ? values_[h.index].f : static_cast<float>(values_[h.index].i);
}

int32_t ParamRegistry::get_int(ParamHandle h) const {
    if (!h.valid() || h.index >= size_) return 0;
    return defs_[h.index]->type == ParamType::Int32 ? values_[h.index].i : static_cast<int32_t>(values_[h.index].f);
}

ParamSetResult ParamRegistry::set(ParamHandle h, float value) {
    if (!h.valid() || h.index >= size_) return ParamSetResult::UnknownName;
    const ParamDef& d = *defs_[h.index];
    if (!std::isfinite(value)) return ParamSetResult::NotANumber;
    if (d.type == ParamType::Int32 && !is_integral(value)) return ParamSetResult::NotAnInteger;
    if (value < d.min_value || value > d.max_value) return ParamSetResult::OutOfRange;
    if (d.type == ParamType::Float) {
        if (values_[h.index].f == value) return ParamSetResult::Ok;
        values_[h.index].f = value;
    } else {
        int32_t v = static_cast<int32_t>(value);
        if (values_[h.index].i == v) return ParamSetResult::Ok;
        values_[h.index].i = v;
    }
    ++generation_;
    last_changed_ = h;
    return ParamSetResult::Ok;
}

ParamSetResult ParamRegistry::set(const char* name, float value) { return set(find(name), value); }

ParamSetResult ParamRegistry::set_from_text(const char* name, const char* text) {
    ParamHandle h = find(name);
    if (!h.valid()) return ParamSetResult::UnknownName;
    float value = 0.f;
    if (defs_[h.index]->type == ParamType::Int32) {
        int32_t i = 0;
        if (parse_int(text, i)) {
            // Integers beyond float's exact range never pass the range check anyway.
            value = static_cast<float>(i);
        } else {
            if (!parse_float(text, value)) return ParamSetResult::NotANumber;
            // A whole number written as a float (1e1) is that number, and its range decides (one
            // too large for int32 is simply out of range).
            if (!is_integral(value)) return ParamSetResult::NotAnInteger;
        }
    } else if (!parse_float(text, value)) {
        return ParamSetResult::NotANumber;
    }
    return set(h, value);
}

void ParamRegistry::reset(ParamHandle h) {
    const ParamDef& d = *defs_[h.index];
    Value v;
    if (d.type == ParamType::Float) {
        v.f = d.default_value;
    } else {
        v.i = static_cast<int32_t>(d.default_value);
    }
    // Compared as the type stored; a float by its bits, so -0 and a NaN reset like any change.
    const bool same = d.type == ParamType::Float ? float_bits(v.f) == float_bits(values_[h.index].f) : v.i == values_[h.index].i;
    if (!same) {
        values_[h.index] = v;
        ++generation_;
        last_changed_ = h;
    }
}

void ParamRegistry::reset_all() {
    for (size_t k = 0; k < size_; ++k) reset(ParamHandle{static_cast<uint16_t>(k)});
}

bool ParamRegistry::is_default(ParamHandle h) const {
    const ParamDef& d = *defs_[h.index];
    return d.type == ParamType::Float ? values_[h.index].f == d.default_value
                                      : values_[h.index].i == static_cast<int32_t>(d.default_value);
}

void ParamRegistry::print(ParamHandle h, Printer& out) const {
    const ParamDef& d = *defs_[h.index];
    char mark = is_default(h) ? ' ' : '*';
    if (d.type == ParamType::Float) {
        out.printf("%c %-16s = %-10g [%g .. %g] %s: %s\n", mark, d.name, static_cast<double>(values_[h.index].f),
                   static_cast<double>(d.min_value), static_cast<double>(d.max_value), d.unit, d.description);
    } else {
        out.printf("%c %-16s = %-10ld [%ld .. %ld] %s: %s\n", mark, d.name, static_cast<long>(values_[h.index].i),
                   static_cast<long>(d.min_value), static_cast<long>(d.max_value), d.unit, d.description);
    }
}

void ParamRegistry::explain(ParamSetResult result, const char* name, const char* text, Printer& out) const {
    ParamHandle h = find(name);
    switch (result) {
        case ParamSetResult::Ok:
            return;
        case ParamSetResult::UnknownName:
            out.printf("param: unknown parameter '%s' (try 'param show')\n", name);
            return;
        case ParamSetResult::NotANumber:
            out.printf("param: '%s' is not a number\n", text);
            return;
        case ParamSetResult::NotAnInteger:
            out.printf("param: %s is an integer, '%s' is not\n", name, text);
            return;
        case ParamSetResult::OutOfRange: {
            const ParamDef& d = def(h);
            out.printf("param: %s = %s refused: outside [%g .. %g] %s\n", name, text,
                       static_cast<double>(d.min_value), static_cast<double>(d.max_value), d.unit);
            return;
        }
    }
}

bool param_name_matches(const char* pattern, const char* name) {
    // Iterative glob with single-star backtracking: linear for the patterns a console sees.
    const char* star = nullptr;
    const char* resume = nullptr;
    while (*name != '\0') {
        if (*pattern == '*') {
            star = pattern++;
            resume = name;
        } else if (*pattern == *name) {
            ++pattern;
            ++name;
        } else if (star != nullptr) {
            pattern = star + 1;
            name = ++resume;
        } else {
            return false;
        }
    }
    while (*pattern == '*') ++pattern;
    return *pattern == '\0';
}

}  // namespace core
