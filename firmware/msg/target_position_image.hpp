#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// A camera detection of the target: pixels from the image's top-left corner, distance from the
// projection centre, their noise variances, and the gimbal angles at capture time.
struct TargetPositionImage {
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

inline void print_fields(const TargetPositionImage& m, core::Printer& out) {
    print_float(out, "u_px", m.u_px);
    print_float(out, "v_px", m.v_px);
    print_float(out, "distance_m", m.distance_m);
    print_float(out, "var_u_px2", m.var_u_px2);
    print_float(out, "var_v_px2", m.var_v_px2);
    print_float(out, "var_dist_m2", m.var_distance_m2);
    print_float(out, "gimbal_pitch", m.gimbal_pitch_rad);
    print_float(out, "gimbal_yaw", m.gimbal_yaw_rad);
}

}  // namespace msg
