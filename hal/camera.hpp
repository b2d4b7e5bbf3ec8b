#pragma once
#include <cstdint>

namespace hal {

// One detection of the target by the vision pipeline: pixel coordinates from the image's top-left
// corner, distance from the projection centre, their noise variances, and the gimbal angles at
// the moment of capture.
struct CameraDetection {
    uint64_t timestamp_us = 0;
    float u_px = 0.f;
    float v_px = 0.f;
    float distance_m = 0.f;
    float var_u_px2 = 0.f;
    float var_v_px2 = 0.f;
    float var_distance_m2 = 0.f;
    float gimbal_pitch_rad = 0.f;
    float gimbal_yaw_rad = 0.f;
};

class Camera {
public:
    virtual ~Camera() = default;
    virtual bool read(CameraDetection& out) = 0;
};

}  // namespace hal
