#pragma once
#include <cmath>
#include <cstdint>

namespace sim {

// A sensor's sampling instants on the simulation clock: every period, rounded to whole
// microseconds and observed at the first physics step at or after each instant. Rate 0 (or less)
// never fires.
class Schedule {
public:
    explicit Schedule(double rate_hz)
        : period_us_(rate_hz > 0 ? static_cast<uint64_t>(std::llround(1e6 / rate_hz)) : 0) {}

    bool due(uint64_t now_us) {
        if (period_us_ == 0 || now_us < next_us_) return false;
        next_us_ += period_us_;
        if (next_us_ <= now_us) next_us_ = now_us + period_us_;  // never queue a burst
        return true;
    }
    // Whether due(now_us) would fire, without consuming the instant.
    bool pending(uint64_t now_us) const { return period_us_ != 0 && now_us >= next_us_; }
    uint64_t period_us() const { return period_us_; }

private:
    uint64_t period_us_;
    uint64_t next_us_ = 0;
};

}  // namespace sim
