#pragma once
#include <cstdint>

namespace hal {

// Body frame (FRD: x forward, y right, z down).
struct ImuSample {
    uint64_t timestamp_us = 0;
    float gyro_rad_s[3] = {};
    float accel_m_s2[3] = {};  // specific force: reads -g on z when level and at rest
};

class Imu {
public:
    virtual ~Imu() = default;
    // True when a sample newer than the previous call was written to out.
    virtual bool read(ImuSample& out) = 0;
};

}  // namespace hal
