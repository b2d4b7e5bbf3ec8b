#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/core/printer.hpp"

namespace core {

enum class ParamType : uint8_t { Float,
                                 Int32 };

// One row of a module's static parameter table. Integer parameters keep their bounds in the
// float fields too (exact up to 2^24, far beyond any node-ID or rate).
struct ParamDef {
    const char* name;  // at most ParamRegistry::kMaxNameLength characters, upper case by convention
    ParamType type;
    float default_value;
    float min_value;
    float max_value;
    const char* unit;
    const char* description;
};

// A parameter's slot in the registry, found once at init so every later read is an array index.
struct ParamHandle {
    static constexpr uint16_t kInvalid = 0xFFFF;
    uint16_t index = kInvalid;
    bool valid() const { return index != kInvalid; }
};

enum class ParamSetResult : uint8_t { Ok,
                                      UnknownName,
                                      OutOfRange,
                                      NotANumber,
                                      NotAnInteger };

// The parameter table of the whole vehicle. Modules add their static ParamDef arrays at init;
// values live here. Every accepted change bumps generation(), so a module re-reads its cached
// values only when something changed.
class ParamRegistry {
public:
    static constexpr size_t kCapacity = 256;
    static constexpr size_t kMaxNameLength = 16;

    // Adds a table; false (nothing added, and the reason logged with the parameter's name) when a
    // name is too long, duplicated, its default is outside its range, or the registry is full.
    // stride is the distance between rows, for definitions that sit inside larger rows
    // (core::ParamField).
    bool add(const ParamDef* defs, size_t count, size_t stride = sizeof(ParamDef));

    ParamHandle find(const char* name) const;
    size_t size() const { return size_; }
    const ParamDef& def(ParamHandle h) const { return *defs_[h.index]; }
    // The index-th parameter in table order; invalid past the table.
    ParamHandle at(size_t index) const { return index < size_ ? ParamHandle{static_cast<uint16_t>(index)} : ParamHandle{}; }

    float get_float(ParamHandle h) const;
    int32_t get_int(ParamHandle h) const;

    ParamSetResult set(ParamHandle h, float value);
    ParamSetResult set(const char* name, float value);
    // Parses text as the parameter's type; the result says why a value was refused.
    ParamSetResult set_from_text(const char* name, const char* text);

    void reset(ParamHandle h);
    void reset_all();
    bool is_default(ParamHandle h) const;

    uint32_t generation() const { return generation_; }
    // The parameter of the latest change (invalid after a table was added): with generation()
    // one ahead of a reader's, the one value that reader needs to look at again (the logger).
    ParamHandle last_changed() const { return last_changed_; }

    // "NAME = VALUE [min .. max] unit: description", one parameter a line.
    void print(ParamHandle h, Printer& out) const;
    // A one-line reason for a refused set, naming the allowed range.
    void explain(ParamSetResult result, const char* name, const char* text, Printer& out) const;

private:
    union Value {
        float f;
        int32_t i;
    };
    const ParamDef* defs_[kCapacity] = {};
    Value values_[kCapacity] = {};
    size_t size_ = 0;
    uint32_t generation_ = 1;
    ParamHandle last_changed_;
};

// Matches NAME against a pattern where a trailing or inner '*' matches any run of characters.
bool param_name_matches(const char* pattern, const char* name);

}  // namespace core
