#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// The navigation filter's view of its own health. The covariance blocks are of the error state at
// the fusion horizon (the delayed time the filter fuses measurements at, horizon_time_us), with
// the state it holds there, so a referee can compare both against the truth of that instant.
// Attitude error is the rotation vector in NED: q_true = exp(dtheta) * q_est.
// Symmetric 3x3 blocks are stored as xx, xy, xz, yy, yz, zz.
struct EstimatorStatus {
    uint64_t timestamp_us = 0;
    uint64_t horizon_time_us = 0;
    float horizon_q[4] = {1.f, 0.f, 0.f, 0.f};
    float horizon_velocity_m_s[3] = {};
    float horizon_position_m[3] = {};
    float cov_attitude[6] = {};
    float cov_velocity[6] = {};
    float cov_position[6] = {};
    float var_gyro_bias[3] = {};
    float var_accel_bias[3] = {};
    float gyro_bias_rad_s[3] = {};
    float accel_bias_m_s2[3] = {};
    // Last innovation and test ratio (innovation^2 / (gate^2 * its variance)) per measurement.
    float innov_position_m[3] = {};
    float innov_velocity_m_s[3] = {};
    float innov_heading_rad = 0.f;
    float test_ratio_position = 0.f;  // largest of the three axes
    float test_ratio_velocity = 0.f;
    float test_ratio_heading = 0.f;
    // Normalised innovation squared of the latest fusion (innovation^2 / its variance, summed).
    float nis_position = 0.f;
    float nis_velocity = 0.f;
    float nis_heading = 0.f;
    // Mean of those over every fused measurement since start: 3, 3 and 1 for a consistent filter
    // (chi-square with 3, 3 and 1 degrees of freedom).
    float nis_position_mean = 0.f;
    float nis_velocity_mean = 0.f;
    float nis_heading_mean = 0.f;
    uint32_t fused_position = 0;
    uint32_t fused_velocity = 0;
    uint32_t fused_heading = 0;
    uint32_t rejected_position = 0;
    uint32_t rejected_velocity = 0;
    uint32_t rejected_heading = 0;
    uint32_t resets_position = 0;
    uint32_t resets_velocity = 0;
    uint32_t resets_heading = 0;
    uint32_t accel_clipped = 0;     // IMU samples with an accelerometer axis at its range
    uint32_t imu_lost = 0;          // IMU samples missing between those that arrived
    uint32_t mag_disturbed = 0;     // magnetometer samples left out: strength or inclination off
    uint32_t rejected_samples = 0;  // IMU/fix/mag samples with non-finite values or bad time steps
    bool tilt_aligned = false;
    bool yaw_aligned = false;
    bool mag_used = false;           // heading from the magnetometer (else from the fix's velocity)
    bool mag_disturbed_now = false;  // the latest magnetometer sample was disturbed
    bool healthy = false;            // aligned, and no measurement rejected for longer than its timeout
};

inline void print_fields(const EstimatorStatus& m, core::Printer& out) {
    print_bool(out, "tilt_aligned", m.tilt_aligned);
    print_bool(out, "yaw_aligned", m.yaw_aligned);
    print_bool(out, "mag_used", m.mag_used);
    print_bool(out, "healthy", m.healthy);
    print_uint(out, "horizon_us", static_cast<unsigned long>(m.horizon_time_us));
    const float var_att[3] = {m.cov_attitude[0], m.cov_attitude[3], m.cov_attitude[5]};
    const float var_vel[3] = {m.cov_velocity[0], m.cov_velocity[3], m.cov_velocity[5]};
    const float var_pos[3] = {m.cov_position[0], m.cov_position[3], m.cov_position[5]};
    print_vec3(out, "var_att", var_att);
    print_vec3(out, "var_vel", var_vel);
    print_vec3(out, "var_pos", var_pos);
    print_vec3(out, "var_gyro_bias", m.var_gyro_bias);
    print_vec3(out, "var_acc_bias", m.var_accel_bias);
    print_vec3(out, "gyro_bias", m.gyro_bias_rad_s);
    print_vec3(out, "accel_bias", m.accel_bias_m_s2);
    print_vec3(out, "innov_pos", m.innov_position_m);
    print_vec3(out, "innov_vel", m.innov_velocity_m_s);
    print_float(out, "innov_heading", m.innov_heading_rad);
    print_float(out, "ratio_pos", m.test_ratio_position);
    print_float(out, "ratio_vel", m.test_ratio_velocity);
    print_float(out, "ratio_heading", m.test_ratio_heading);
    print_float(out, "nis_pos", m.nis_position);
    print_float(out, "nis_vel", m.nis_velocity);
    print_float(out, "nis_heading", m.nis_heading);
    const float nis_mean[3] = {m.nis_position_mean, m.nis_velocity_mean, m.nis_heading_mean};
    print_vec3(out, "nis_mean", nis_mean);  // position, velocity (3 if consistent), heading (1)
    out.printf("  %-14s pos %lu vel %lu hdg %lu\n", "fused", static_cast<unsigned long>(m.fused_position),
               static_cast<unsigned long>(m.fused_velocity), static_cast<unsigned long>(m.fused_heading));
    out.printf("  %-14s pos %lu vel %lu hdg %lu\n", "rejected", static_cast<unsigned long>(m.rejected_position),
               static_cast<unsigned long>(m.rejected_velocity), static_cast<unsigned long>(m.rejected_heading));
    out.printf("  %-14s pos %lu vel %lu hdg %lu\n", "resets", static_cast<unsigned long>(m.resets_position),
               static_cast<unsigned long>(m.resets_velocity), static_cast<unsigned long>(m.resets_heading));
    print_uint(out, "accel_clipped", static_cast<unsigned long>(m.accel_clipped));
    print_uint(out, "imu_lost", static_cast<unsigned long>(m.imu_lost));
    print_uint(out, "mag_disturbed", static_cast<unsigned long>(m.mag_disturbed));
    print_bool(out, "mag_dist_now", m.mag_disturbed_now);
    print_uint(out, "bad_samples", static_cast<unsigned long>(m.rejected_samples));
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const EstimatorStatus& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("horizon_time_us", m.horizon_time_us);
    v("horizon_q", m.horizon_q);
    v("horizon_velocity_m_s", m.horizon_velocity_m_s);
    v("horizon_position_m", m.horizon_position_m);
    v("cov_attitude", m.cov_attitude);
    v("cov_velocity", m.cov_velocity);
    v("cov_position", m.cov_position);
    v("var_gyro_bias", m.var_gyro_bias);
    v("var_accel_bias", m.var_accel_bias);
    v("gyro_bias_rad_s", m.gyro_bias_rad_s);
    v("accel_bias_m_s2", m.accel_bias_m_s2);
    v("innov_position_m", m.innov_position_m);
    v("innov_velocity_m_s", m.innov_velocity_m_s);
    v("innov_heading_rad", m.innov_heading_rad);
    v("test_ratio_position", m.test_ratio_position);
    v("test_ratio_velocity", m.test_ratio_velocity);
    v("test_ratio_heading", m.test_ratio_heading);
    v("nis_position", m.nis_position);
    v("nis_velocity", m.nis_velocity);
    v("nis_heading", m.nis_heading);
    v("nis_position_mean", m.nis_position_mean);
    v("nis_velocity_mean", m.nis_velocity_mean);
    v("nis_heading_mean", m.nis_heading_mean);
    v("fused_position", m.fused_position);
    v("fused_velocity", m.fused_velocity);
    v("fused_heading", m.fused_heading);
    v("rejected_position", m.rejected_position);
    v("rejected_velocity", m.rejected_velocity);
    v("rejected_heading", m.rejected_heading);
    v("resets_position", m.resets_position);
    v("resets_velocity", m.resets_velocity);
    v("resets_heading", m.resets_heading);
    v("accel_clipped", m.accel_clipped);
    v("imu_lost", m.imu_lost);
    v("mag_disturbed", m.mag_disturbed);
    v("rejected_samples", m.rejected_samples);
    v("tilt_aligned", m.tilt_aligned);
    v("yaw_aligned", m.yaw_aligned);
    v("mag_used", m.mag_used);
    v("mag_disturbed_now", m.mag_disturbed_now);
    v("healthy", m.healthy);
}

}  // namespace msg
