#pragma once
#include "firmware/core/printer.hpp"

namespace msg {

// Shared formatting for the `listener` output, so every message prints vectors the same way.
inline void print_vec3(core::Printer& out, const char* name, const float v[3]) {
    out.printf("  %-14s %10.4f %10.4f %10.4f\n", name, static_cast<double>(v[0]), static_cast<double>(v[1]),
               static_cast<double>(v[2]));
}

inline void print_float(core::Printer& out, const char* name, float v) {
    out.printf("  %-14s %10.4f\n", name, static_cast<double>(v));
}

inline void print_bool(core::Printer& out, const char* name, bool v) {
    out.printf("  %-14s %s\n", name, v ? "true" : "false");
}

inline void print_uint(core::Printer& out, const char* name, unsigned long v) {
    out.printf("  %-14s %lu\n", name, v);
}

}  // namespace msg
