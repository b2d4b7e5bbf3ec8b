#pragma once
#include <cstdint>

namespace hal {

// Magnetic field in the body frame (FRD), in gauss, hard-iron offset not removed.
struct MagSample {
    uint64_t timestamp_us = 0;  // measurement time
    float field_gauss[3] = {};
};

class Magnetometer {
public:
    virtual ~Magnetometer() = default;
    // True when a sample newer than the previous call was written to out.
    virtual bool read(MagSample& out) = 0;
};

}  // namespace hal
