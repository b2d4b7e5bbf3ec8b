#pragma once
#include <cstdint>
#include <cstring>
#include <utility>

#include "firmware/core/printer.hpp"

namespace core {

// `listener`'s lines for a message that gives only its visit_fields (core/ulog_fields.hpp): one
// field a line, as firmware/msg/print_helpers.hpp prints them. A sensor added by the
// registration (hal/can_sensors.hpp) needs no printing code of its own; a message with a
// print_fields of its own (found by ADL, and preferred as a non-template) prints as it says.
// The timestamp is left out: `listener` prints it above the fields.
class FieldPrinter {
public:
    explicit FieldPrinter(Printer& out) : out_(out) {}
    void operator()(const char* name, float v) { out_.printf("  %-14s %10.4f\n", name, static_cast<double>(v)); }
    void operator()(const char* name, bool v) { out_.printf("  %-14s %s\n", name, v ? "true" : "false"); }
    void operator()(const char* name, uint64_t v) {
        if (std::strcmp(name, "timestamp") == 0) return;
        out_.printf("  %-14s %llu\n", name, static_cast<unsigned long long>(v));
    }

private:
    Printer& out_;
};

template <class T>
auto print_fields(const T& m, Printer& out) -> decltype(visit_fields(m, std::declval<FieldPrinter&>())) {
    FieldPrinter p(out);
    visit_fields(m, p);
}

}  // namespace core
