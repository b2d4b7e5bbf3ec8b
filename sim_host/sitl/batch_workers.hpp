#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "sim_host/sitl/run_result.hpp"

namespace sitl {

// What the batch's table (format_batch_table) and exit status need of a run, as text a worker
// process sends to the batch's parent: every double to its last bit (hexadecimal), strings with
// their length, so the parent's table is the one a single process would have printed.
std::string encode_table_row(const RunResult& r);
// False (and `out` unspecified) when the text is not one encode_table_row wrote.
bool decode_table_row(const std::string& text, RunResult& out);

// One run of a batch as its worker reports it: what to print for it, and its table row.
struct BatchReport {
    std::string printed;
    RunResult row;
};

// Flies runs 0..count-1 of a batch on `workers` processes (fork, so every run starts from the
// same state as in a single process: runs are independent and bit-identical either way). Run j
// flies in worker j % workers through fly_one(j); this process gets on_report(j, report) in the
// runs' order, whatever order they finish in. The error is empty when every run reported, else
// fly_one's (a setup error, the same for every run: `setup` is true), or a worker that died.
struct BatchError {
    std::string error;
    bool setup = false;
};
using FlyOne = std::function<bool(uint32_t run, BatchReport& out, std::string& error)>;
using OnReport = std::function<void(uint32_t run, const BatchReport& report)>;
BatchError run_batch_workers(uint32_t count, uint32_t workers, const FlyOne& fly_one, const OnReport& on_report);

// The cores this machine has online (at least 1): --jobs' default.
uint32_t online_cores();

}  // namespace sitl
