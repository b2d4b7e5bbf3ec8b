#pragma once
#include <cstdint>

#include "firmware/msg/print_helpers.hpp"

namespace msg {

// The tracker's estimate: position and velocity in local NED with their variances (the diagonal
// of the Kalman covariance) and each axis' position-velocity covariance, with the model noise, so
// that a reader can predict the track to any instant (tracking::predict_track). Published every
// tick, corrected or not: timestamp_us is the instant the state is for, last_correction_us says
// how old the newest detection in it is.
struct TargetPositionNedFiltered {
    uint64_t timestamp_us = 0;
    float position_m[3] = {};
    float velocity_m_s[3] = {};
    float var_position_m2[3] = {};
    float var_velocity_m2_s2[3] = {};
    float cov_pos_vel_m2_s[3] = {};
    float sigma_pos[3] = {};  // model noise, m/sqrt(s)
    float sigma_vel[3] = {};  // model noise, m/s/sqrt(s)
    uint64_t last_correction_us = 0;
    uint32_t corrections = 0;
    uint32_t rejected = 0;        // detections refused (non-finite or non-positive-definite covariance)
    uint32_t gated = 0;           // detections refused by the innovation gate (NIS above TRK_NIS_GATE)
    float nis = 0.f;              // normalised innovation squared of the newest detection (3 dof)
    float accel_m_s2[3] = {};     // the model's acceleration now (zero for constant velocity)
    float turn_rate_rad_s = 0.f;  // the model's horizontal turn rate (zero for constant velocity)
    float var_turn_rate = 0.f;    // its variance, (rad/s)^2
    uint8_t model = 0;            // TRK_MODEL: 0 constant velocity, 1 constant turn rate
    bool initialised = false;
    // Initialised and corrected within TRK_LOST_TIME: a track that is only being coasted for
    // longer than that is lost, and the next detection starts a new one.
    bool valid = false;
    // The latest run of detections at the camera's rate in this track is long enough
    // (TRK_CONF_*): the truck, not stray detections; kept while the track coasts, lost with a
    // detection after a gap until a new run earns it. What the search may pursue.
    bool confirmed = false;
};

inline void print_fields(const TargetPositionNedFiltered& m, core::Printer& out) {
    print_vec3(out, "position_m", m.position_m);
    print_vec3(out, "velocity_m_s", m.velocity_m_s);
    print_vec3(out, "var_position", m.var_position_m2);
    print_vec3(out, "var_velocity", m.var_velocity_m2_s2);
    print_vec3(out, "cov_pos_vel", m.cov_pos_vel_m2_s);
    out.printf("  %-14s %.3f s\n", "last_correct", static_cast<double>(m.last_correction_us) * 1e-6);
    print_uint(out, "corrections", m.corrections);
    print_uint(out, "rejected", m.rejected);
    print_uint(out, "gated", m.gated);
    print_float(out, "nis", m.nis);
    print_vec3(out, "accel_m_s2", m.accel_m_s2);
    print_float(out, "turn_rate", m.turn_rate_rad_s);
    print_float(out, "var_turn_rate", m.var_turn_rate);
    print_uint(out, "model", m.model);
    print_bool(out, "initialised", m.initialised);
    print_bool(out, "valid", m.valid);
    print_bool(out, "confirmed", m.confirmed);
}

// The fields in order, for the ULog logger (core/ulog_fields.hpp).
template <class V>
void visit_fields(const TargetPositionNedFiltered& m, V& v) {
    v("timestamp", m.timestamp_us);
    v("position_m", m.position_m);
    v("velocity_m_s", m.velocity_m_s);
    v("var_position_m2", m.var_position_m2);
    v("var_velocity_m2_s2", m.var_velocity_m2_s2);
    v("cov_pos_vel_m2_s", m.cov_pos_vel_m2_s);
    v("sigma_pos", m.sigma_pos);
    v("sigma_vel", m.sigma_vel);
    v("last_correction_us", m.last_correction_us);
    v("corrections", m.corrections);
    v("rejected", m.rejected);
    v("gated", m.gated);
    v("nis", m.nis);
    v("accel_m_s2", m.accel_m_s2);
    v("turn_rate_rad_s", m.turn_rate_rad_s);
    v("var_turn_rate", m.var_turn_rate);
    v("model", m.model);
    v("initialised", m.initialised);
    v("valid", m.valid);
    v("confirmed", m.confirmed);
}

}  // namespace msg
