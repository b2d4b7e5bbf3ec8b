#include "sim_host/sitl/batch_progress.hpp"

#include <cmath>

namespace sitl {

BatchProgress::BatchProgress(uint32_t total, std::FILE* out) : total_(total), out_(out) {}

void BatchProgress::done(bool success) {
    ++done_;
    if (success) ++successes_;
    if (out_ == nullptr) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double left = done_ > 0 ? elapsed / done_ * (total_ - done_) : 0.0;
    const unsigned long secs = static_cast<unsigned long>(std::lround(left));
    // \r and erase-to-end: the line is redrawn, not scrolled.
    std::fprintf(out_, "\r%u/%u runs, %u successful (%.1f %%), %lu:%02lu left\033[K", done_, total_, successes_,
                 100.0 * successes_ / done_, secs / 60, secs % 60);
    std::fflush(out_);
}

void BatchProgress::clear() {
    if (out_ != nullptr && done_ > 0) {
        std::fputs("\r\033[K", out_);
        std::fflush(out_);
    }
}

void BatchProgress::finish() {
    if (out_ != nullptr && done_ > 0) std::fputc('\n', out_);
}

}  // namespace sitl
