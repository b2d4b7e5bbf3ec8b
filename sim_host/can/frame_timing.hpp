#pragma once
#include <cstdint>

#include "hal/can_bus.hpp"

namespace simcan {

// Worst-case length of a classic CAN frame on the wire, in bits, including stuff bits and the
// 3-bit interframe space (Davis, Burns, Bril, Lukkien 2007, "Controller Area Network (CAN)
// schedulability analysis"): g + 8n + 13 + floor((g + 8n - 1) / 4), with g = 34 for 11-bit and
// g = 54 for 29-bit identifiers. A full extended frame is 160 bits: 160 us at 1 Mbit/s.
constexpr uint32_t worst_case_frame_bits(bool extended, uint32_t data_len) {
    const uint32_t g = extended ? 54u : 34u;
    const uint32_t n = data_len > 8 ? 8u : data_len;
    return g + 8u * n + 13u + (g + 8u * n - 1u) / 4u;
}

inline uint32_t worst_case_frame_bits(const hal::CanFrame& f) {
    return worst_case_frame_bits(f.extended(), f.remote() ? 0u : f.len);
}

// An error flag plus delimiter, worst case (a corrupted frame costs this on top of itself).
constexpr uint32_t kErrorFrameBits = 20;

}  // namespace simcan
