#pragma once
#include <chrono>
#include <cstdint>
#include <cstdio>

namespace sitl {

// One status line for a batch, rewritten in place after each run: runs done, successes so far,
// the time left at the pace so far. Given no stream (not a terminal) it prints nothing.
class BatchProgress {
public:
    BatchProgress(uint32_t total, std::FILE* out);
    void done(bool success);
    // Erases the line before other output on the same terminal (the per-run lines on stdout).
    void clear();
    void finish();

private:
    uint32_t total_;
    std::FILE* out_;
    uint32_t done_ = 0;
    uint32_t successes_ = 0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace sitl
