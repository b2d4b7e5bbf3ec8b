#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "firmware/mavlink/parser.hpp"

namespace mavlink_test {

struct Golden {
    const char* name;
    int version;
    uint8_t sysid, compid, seq;
    const char* hex;
};

#define GOLDEN(n, v, s, c, q, h) {#n, v, s, c, q, h},
inline const Golden kGolden[] = {
#include "tests/unit/mavlink/golden_frames.inc"
};
#undef GOLDEN

inline std::vector<uint8_t> from_hex(const char* hex) {
    std::vector<uint8_t> out;
    for (size_t k = 0; hex[k] != '\0' && hex[k + 1] != '\0'; k += 2) {
        out.push_back(static_cast<uint8_t>(std::stoi(std::string(hex + k, 2), nullptr, 16)));
    }
    return out;
}

inline const Golden& golden(const char* name) {
    for (const Golden& g : kGolden) {
        if (std::strcmp(g.name, name) == 0) return g;
    }
    return kGolden[0];
}

inline std::vector<uint8_t> golden_bytes(const char* name) { return from_hex(golden(name).hex); }

// Feeds bytes to the parser; returns how many frames it accepted (the last one in parser.frame()).
inline int feed(mavlink::Parser& parser, const std::vector<uint8_t>& bytes) {
    int frames = 0;
    for (uint8_t b : bytes) frames += parser.push(b) ? 1 : 0;
    return frames;
}

}  // namespace mavlink_test
