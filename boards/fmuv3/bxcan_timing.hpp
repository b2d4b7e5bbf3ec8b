#pragma once
#include <cstdint>

namespace fmuv3 {

// Bit timing of the STM32 bxCAN (RM0090 32.7.7): a bit is 1 + BS1 + BS2 time quanta of
// BRP APB1 cycles each; the sample point is at the end of BS1. No register access here, so it
// is unit-tested on the host.
struct BxcanTiming {
    uint32_t prescaler = 0;  // BRP, 1..1024
    uint32_t bs1 = 0;        // time segment 1 (propagation + phase 1), 1..16 quanta
    uint32_t bs2 = 0;        // phase segment 2, 1..8 quanta
    uint32_t sjw = 0;        // resynchronisation jump width, 1..4 quanta

    uint32_t quanta_per_bit() const { return 1 + bs1 + bs2; }
    // Sample point in tenths of a percent of the bit time, e.g. 857 for 85.7 %.
    uint32_t sample_point_permille() const { return 1000 * (1 + bs1) / quanta_per_bit(); }
    // The CAN_BTR value (loop-back and silent mode off).
    uint32_t btr() const { return ((sjw - 1) << 24) | ((bs2 - 1) << 20) | ((bs1 - 1) << 16) | (prescaler - 1); }
};

// Chooses the timing for an exact bit rate from the peripheral clock: 8 to 25 quanta a bit (fine
// enough to place the sample point, within the segment limits), the sample point closest to
// 87.5 % (the CiA 301 / Cyphal recommendation for 1 Mbit/s), on a tie the finer quantum;
// SJW 1 quantum. False when the clock cannot make the rate exactly, or the rate is outside
// 10 kbit/s .. 1 Mbit/s (classic CAN).
bool compute_bxcan_timing(uint32_t pclk_hz, uint32_t bitrate, BxcanTiming& out);

}  // namespace fmuv3
