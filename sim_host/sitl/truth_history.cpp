#include "sim_host/sitl/truth_history.hpp"

namespace sitl {

void TruthHistory::push(const TruthSample& s) {
    if (count_ > 0 && s.time_us <= nth(count_ - 1).time_us) return;
    while (count_ > 0 && s.time_us - nth(0).time_us > span_us_) {
        head_ = (head_ + 1) & (ring_.size() - 1);
        --count_;
    }
    if (count_ == ring_.size()) {
        // Full yet all within the span: grow once, oldest first, so the order stays simple.
        std::vector<TruthSample> grown(ring_.empty() ? 64 : 2 * ring_.size());
        for (size_t k = 0; k < count_; ++k) grown[k] = nth(k);
        ring_.swap(grown);
        head_ = 0;
    }
    ring_[(head_ + count_) & (ring_.size() - 1)] = s;
    ++count_;
}

bool TruthHistory::at(uint64_t t, TruthSample& out) const {
    if (count_ == 0 || t < nth(0).time_us || t > nth(count_ - 1).time_us) return false;
    // Binary search for the first sample at or after t.
    size_t lo = 0, hi = count_ - 1;
    while (lo < hi) {
        size_t mid = (lo + hi) / 2;
        if (nth(mid).time_us < t) lo = mid + 1;
        else hi = mid;
    }
    const TruthSample& b = nth(lo);
    if (b.time_us == t || lo == 0) {
        out = b;
        return true;
    }
    const TruthSample& a = nth(lo - 1);
    const double f = static_cast<double>(t - a.time_us) / static_cast<double>(b.time_us - a.time_us);
    out.time_us = t;
    out.position_ned = a.position_ned + f * (b.position_ned - a.position_ned);
    out.velocity_ned = a.velocity_ned + f * (b.velocity_ned - a.velocity_ned);
    out.attitude = a.attitude.slerp(f, b.attitude);
    return true;
}

}  // namespace sitl
