#include "boards/fmuv3/bxcan_timing.hpp"

namespace fmuv3 {

namespace {
constexpr uint32_t kMinQuanta = 8;
constexpr uint32_t kMaxQuanta = 25;  // 1 + 16 + 8
constexpr uint32_t kMaxBs1 = 16;
constexpr uint32_t kMaxBs2 = 8;
constexpr uint32_t kMaxPrescaler = 1024;
constexpr uint32_t kTargetPermille = 875;

uint32_t distance(uint32_t a, uint32_t b) { return a > b ? a - b : b - a; }
}  // namespace

bool compute_bxcan_timing(uint32_t pclk_hz, uint32_t bitrate, BxcanTiming& out) {
    if (bitrate < 10000 || bitrate > 1000000 || pclk_hz % bitrate != 0) return false;
    const uint32_t quanta_total = pclk_hz / bitrate;  // prescaler x quanta per bit
    bool found = false;
    BxcanTiming best;
    uint32_t best_error = 0;
    // From the most quanta per bit down, so that on equal sample-point error the finer quantum
    // (found first) is kept.
    for (uint32_t quanta = kMaxQuanta; quanta >= kMinQuanta; --quanta) {
        if (quanta_total % quanta != 0) continue;
        const uint32_t prescaler = quanta_total / quanta;
        if (prescaler > kMaxPrescaler) continue;
        for (uint32_t bs2 = 1; bs2 <= kMaxBs2; ++bs2) {
            const uint32_t bs1 = quanta - 1 - bs2;
            if (bs1 < 1 || bs1 > kMaxBs1) continue;
            BxcanTiming t;
            t.prescaler = prescaler;
            t.bs1 = bs1;
            t.bs2 = bs2;
            t.sjw = 1;
            const uint32_t error = distance(1000 * (1 + bs1), kTargetPermille * quanta);  // scaled by quanta
            // Compare errors as fractions of the bit: error / (1000 * quanta).
            if (!found || static_cast<uint64_t>(error) * best.quanta_per_bit() <
                              static_cast<uint64_t>(best_error) * quanta) {
                best = t;
                best_error = error;
                found = true;
            }
        }
    }
    if (found) out = best;
    return found;
}

}  // namespace fmuv3
