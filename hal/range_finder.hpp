#pragma once
#include <cstdint>

#include "hal/sample_source.hpp"

namespace hal {

struct RangeSample {
    uint64_t timestamp_us = 0;
    float distance_m = 0.f;
    float min_range_m = 0.f;
    float max_range_m = 0.f;
    // False when the reading is outside [min, max] or when no reading arrived within the
    // driver's timeout: stale data is never passed on as current.
    bool valid = false;
};

// read() fills the latest sample; true when it is newer than at the previous call.
using RangeFinder = SampleSource<RangeSample>;

}  // namespace hal
