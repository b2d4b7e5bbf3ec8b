#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"
#include "hal/camera.hpp"

namespace msg {

// A camera detection of the target: pixels from the image's top-left corner, distance from the
// projection centre, their noise variances, and the gimbal angles at capture time.
// One struct from the driver to the topic: the HAL's sample is the message.
using TargetPositionImage = hal::CameraDetection;

}  // namespace msg

// Printed by `listener` (found by argument-dependent lookup on the HAL type).
namespace hal {

inline void print_fields(const CameraDetection& m, core::Printer& out) {
    msg::print_float(out, "u_px", m.u_px);
    msg::print_float(out, "v_px", m.v_px);
    msg::print_float(out, "distance_m", m.distance_m);
    msg::print_float(out, "var_u_px2", m.var_u_px2);
    msg::print_float(out, "var_v_px2", m.var_v_px2);
    msg::print_float(out, "var_dist_m2", m.var_distance_m2);
    msg::print_float(out, "gimbal_pitch", m.gimbal_pitch_rad);
    msg::print_float(out, "gimbal_yaw", m.gimbal_yaw_rad);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const CameraDetection& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("u_px", m.u_px);
    v("v_px", m.v_px);
    v("distance_m", m.distance_m);
    v("var_u_px2", m.var_u_px2);
    v("var_v_px2", m.var_v_px2);
    v("var_distance_m2", m.var_distance_m2);
    v("gimbal_pitch_rad", m.gimbal_pitch_rad);
    v("gimbal_yaw_rad", m.gimbal_yaw_rad);
}

}  // namespace hal
