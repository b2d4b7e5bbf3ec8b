#include "sim_host/sitl/run_result.hpp"

#include <cmath>
#include <cstdio>
#include <map>

namespace sitl {
namespace {

std::string number(double v, int decimals = 3) {
    if (!std::isfinite(v)) return "null";
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
    return buf;
}

std::string metric(double v, const char* unit) {
    if (!std::isfinite(v)) return "-";
    return number(v, 3) + " " + unit;
}

// "RMS (max ...)" of one error, or n/a when the run had no estimate to judge.
std::string rms_max(double rms, double max, const char* unit, int decimals) {
    if (!std::isfinite(rms)) return "n/a";
    return number(rms, decimals) + " " + unit + " (max " + number(max, decimals) + ")";
}

// A count, or null when not known (negative).
std::string count_or_null(int64_t n) { return n < 0 ? std::string("null") : std::to_string(n); }

// The line on the landing on the truck (missions that fly it).
std::string format_truck_landing(const RunResult& r) {
    std::string out = "  truck landing: first detection to touchdown " + metric(r.first_detection_to_touchdown_s, "s") +
                      "; touchdown relative speed " + metric(r.touchdown_relative_speed_m_s, "m/s") +
                      "; tracking RMS within 10 m " + metric(r.tracking_rms_near_m, "m") +
                      "; truck in view in the final descent ";
    out += std::isfinite(r.final_descent_in_view_fraction)
             ? number(100.0 * r.final_descent_in_view_fraction, 1) + " % of " +
                   std::to_string(r.final_descent_captures) + " captures"
             : std::string("-");
    out += "; aborted descents " + (r.aborted_descents < 0 ? std::string("n/a") : std::to_string(r.aborted_descents));
    return out + "\n";
}

std::string nees(double mean, uint64_t samples) {
    if (!std::isfinite(mean)) return "n/a";
    return number(mean, 2) + " (" + std::to_string(samples) + " samples)";
}

// The two lines on the navigation estimate, judged from the truth.
std::string format_estimation(const RunResult& r) {
    std::string out = "  estimate vs truth: tilt RMS " + rms_max(r.est_tilt_rms_rad, r.est_tilt_max_rad, "rad", 4) +
                      "; yaw RMS " + rms_max(r.est_yaw_rms_rad, r.est_yaw_max_rad, "rad", 4) + "; position RMS " +
                      rms_max(r.est_pos_rms_m, r.est_pos_max_m, "m", 3) + "; velocity RMS " +
                      rms_max(r.est_vel_rms_m_s, r.est_vel_max_m_s, "m/s", 3) + "\n";
    out += "  mean NEES (3 dof): attitude " + nees(r.nees_attitude_mean, r.nees_attitude_samples) + "; velocity " +
           nees(r.nees_velocity_mean, r.nees_velocity_samples) + "; position " +
           nees(r.nees_position_mean, r.nees_position_samples) + "\n";
    if (!std::isnan(r.nis_position_mean)) {
        char line[160];
        std::snprintf(line, sizeof line, "  mean NIS: position %.2f (3 dof), velocity %.2f (3), heading %.2f (1)\n",
                      r.nis_position_mean, r.nis_velocity_mean, r.nis_heading_mean);
        out += line;
    }
    return out;
}

}  // namespace

std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (c < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof(buf), "\\u%04x", c);
                    out += buf;
                } else {
                    out += static_cast<char>(c);
                }
        }
    }
    return out + "\"";
}

std::string format_summary(const RunResult& r) {
    std::string out;
    char line[512];
    std::snprintf(line, sizeof(line), "mission %s, seed %llu: %s%s%s\n", mission_name(r.mission),
                  static_cast<unsigned long long>(r.seed), r.success ? "SUCCESS" : "FAILED",
                  r.success ? "" : " - ", r.success ? "" : r.failure_reason.c_str());
    out += line;
    out += "  outcome: " + r.outcome + (r.outcome_reason.empty() ? "" : " - " + r.outcome_reason) + "\n";
    for (const PhaseResult& p : r.phases) {
        auto at = [](double t) { return std::isfinite(t) ? number(t, 1) + " s" : std::string("-"); };
        std::string when = p.reached ? at(p.start_s) + " .. " + at(p.end_s) : "not reached";
        std::snprintf(line, sizeof(line), "  %-18s %-8s %-24s %s\n", p.name.c_str(),
                      !p.reached ? "-" : p.success ? "ok"
                                                   : "FAILED",
                      when.c_str(), p.detail.c_str());
        out += line;
    }
    std::snprintf(line, sizeof(line),
                  "  platform touchdown error %s; cargo-bed touchdown offset %s; tracking RMS error %s",
                  metric(r.platform_touchdown_error_m, "m").c_str(), metric(r.truck_touchdown_offset_m, "m").c_str(),
                  metric(r.tracking_rms_m, "m").c_str());
    out += line;
    if (std::isfinite(r.hover_max_error_m)) out += "; hover max error " + metric(r.hover_max_error_m, "m");
    out += "\n";
    if (std::isfinite(r.platform_estimate_sigma_m)) {
        std::snprintf(line, sizeof(line),
                      "  platform centre at descent: estimate (%.3f, %.3f) sigma %.3f m, truth (%.3f, %.3f), error %.3f m;"
                      " arrival over the region to touchdown %s\n",
                      r.platform_estimate_north_m, r.platform_estimate_east_m, r.platform_estimate_sigma_m,
                      r.platform_true_north_m, r.platform_true_east_m, r.platform_estimate_error_m,
                      metric(r.platform_arrival_to_touchdown_s, "s").c_str());
        out += line;
    }
    if (r.mission == MissionKind::Full || r.mission == MissionKind::TargetFollowing) out += format_truck_landing(r);
    out += format_estimation(r);
    if (std::isfinite(r.battery_used_mah)) {
        std::snprintf(line, sizeof(line), "  battery: %.0f mAh used, %.0f %% charge left, lowest %.2f V under load%s\n",
                      r.battery_used_mah, 100.0 * r.battery_charge_left, r.battery_lowest_v,
                      r.battery_cut_off ? ", ESC low-voltage cut-off" : "");
        out += line;
    }
    if (!r.failsafes.empty()) {
        out += "  failsafe:";
        for (size_t k = 0; k < r.failsafes.size(); ++k) {
            const FailsafeEvent& e = r.failsafes[k];
            std::snprintf(line, sizeof(line), "%s %s %s at %.1f s", k ? ";" : "", e.condition.c_str(),
                          e.action == "cleared" ? "cleared" : ("-> " + e.action).c_str(), e.time_s);
            out += line;
        }
        out += "\n";
    }
    if (r.can.planned) {
        std::snprintf(line, sizeof(line),
                      "  CAN faults: %llu frames delivered, %llu dropped, %llu corrupted and resent, %llu with a bit "
                      "flipped, %llu flushed by bus-off, %llu babbled; flight controller abandoned %u transfers "
                      "(%u bad CRC)\n",
                      static_cast<unsigned long long>(r.can.delivered), static_cast<unsigned long long>(r.can.dropped),
                      static_cast<unsigned long long>(r.can.corrupted_retransmitted),
                      static_cast<unsigned long long>(r.can.corrupted_delivered),
                      static_cast<unsigned long long>(r.can.flushed_bus_off), static_cast<unsigned long long>(r.can.babble),
                      static_cast<unsigned>(r.can.fc_abandoned_transfers), static_cast<unsigned>(r.can.fc_bad_crc));
        out += line;
    }
    if (r.sensor_faults.planned) {
        const RunResult::SensorFaultFigures& f = r.sensor_faults;
        std::snprintf(line, sizeof(line),
                      "  sensor faults: %llu fixes lost, sonar %llu dropouts and %llu spikes, camera %llu captures "
                      "gave %llu detections (%llu missed, %llu false)\n",
                      static_cast<unsigned long long>(f.fixes_lost), static_cast<unsigned long long>(f.sonar_dropouts),
                      static_cast<unsigned long long>(f.sonar_spikes), static_cast<unsigned long long>(f.camera_captures),
                      static_cast<unsigned long long>(f.camera_detections), static_cast<unsigned long long>(f.camera_missed),
                      static_cast<unsigned long long>(f.camera_false));
        out += line;
    }
    if (r.stack_size_bytes > 0) {
        std::snprintf(line, sizeof(line), "  board main stack: high water %u of %u bytes after the flight\n",
                      static_cast<unsigned>(r.stack_high_water_bytes), static_cast<unsigned>(r.stack_size_bytes));
        out += line;
    }
    std::snprintf(line, sizeof(line), "  simulated %.1f s in %.2f s wall time: real-time factor %.1f (%llu ticks)\n",
                  r.sim_time_s, r.wall_time_s, r.real_time_factor(), static_cast<unsigned long long>(r.ticks));
    out += line;
    return out;
}

std::string format_json(const RunResult& r) {
    std::string out = "{";
    out += "\"mission\":" + json_string(mission_name(r.mission));
    out += ",\"seed\":" + std::to_string(r.seed);
    out += std::string(",\"success\":") + (r.success ? "true" : "false");
    out += ",\"failure_reason\":" + json_string(r.failure_reason);
    out += ",\"outcome\":" + json_string(r.outcome) + ",\"outcome_reason\":" + json_string(r.outcome_reason);
    out += ",\"phases\":[";
    for (size_t k = 0; k < r.phases.size(); ++k) {
        const PhaseResult& p = r.phases[k];
        if (k) out += ",";
        out += "{\"name\":" + json_string(p.name) + ",\"reached\":" + (p.reached ? "true" : "false") +
               ",\"success\":" + (p.success ? "true" : "false") + ",\"start_s\":" + number(p.start_s) +
               ",\"end_s\":" + number(p.end_s) + ",\"detail\":" + json_string(p.detail) + "}";
    }
    out += "]";
    out += ",\"waypoint_times_s\":[";
    for (size_t k = 0; k < r.waypoint_times_s.size(); ++k) out += (k ? "," : "") + number(r.waypoint_times_s[k]);
    out += "]";
    out += ",\"platform_touchdown_error_m\":" + number(r.platform_touchdown_error_m, 4);
    out += ",\"platform_arrival_to_touchdown_s\":" + number(r.platform_arrival_to_touchdown_s, 3);
    out += ",\"platform_estimate_north_m\":" + number(r.platform_estimate_north_m, 4) +
           ",\"platform_estimate_east_m\":" + number(r.platform_estimate_east_m, 4) +
           ",\"platform_estimate_sigma_m\":" + number(r.platform_estimate_sigma_m, 4) +
           ",\"platform_true_north_m\":" + number(r.platform_true_north_m, 4) +
           ",\"platform_true_east_m\":" + number(r.platform_true_east_m, 4) +
           ",\"platform_estimate_error_m\":" + number(r.platform_estimate_error_m, 4);
    out += ",\"truck_touchdown_offset_m\":" + number(r.truck_touchdown_offset_m, 4);
    out += ",\"tracking_rms_m\":" + number(r.tracking_rms_m, 4);
    out += ",\"tracking_rms_near_m\":" + number(r.tracking_rms_near_m, 4);
    out += ",\"first_detection_to_touchdown_s\":" + number(r.first_detection_to_touchdown_s, 3);
    out += ",\"touchdown_relative_speed_m_s\":" + number(r.touchdown_relative_speed_m_s, 4);
    out += ",\"final_descent_in_view_fraction\":" + number(r.final_descent_in_view_fraction, 4);
    out += ",\"final_descent_captures\":" + count_or_null(r.final_descent_captures);
    out += ",\"aborted_descents\":" + count_or_null(r.aborted_descents);
    out += ",\"hover_max_error_m\":" + number(r.hover_max_error_m, 4);
    out += ",\"est_tilt_rms_rad\":" + number(r.est_tilt_rms_rad, 5) + ",\"est_tilt_max_rad\":" + number(r.est_tilt_max_rad, 5);
    out += ",\"est_yaw_rms_rad\":" + number(r.est_yaw_rms_rad, 5) + ",\"est_yaw_max_rad\":" + number(r.est_yaw_max_rad, 5);
    out += ",\"est_pos_rms_m\":" + number(r.est_pos_rms_m, 4) + ",\"est_pos_max_m\":" + number(r.est_pos_max_m, 4);
    out += ",\"est_vel_rms_m_s\":" + number(r.est_vel_rms_m_s, 4) + ",\"est_vel_max_m_s\":" + number(r.est_vel_max_m_s, 4);
    out += ",\"nees_attitude_mean\":" + number(r.nees_attitude_mean, 4) +
           ",\"nees_attitude_samples\":" + std::to_string(r.nees_attitude_samples);
    out += ",\"nees_velocity_mean\":" + number(r.nees_velocity_mean, 4) +
           ",\"nees_velocity_samples\":" + std::to_string(r.nees_velocity_samples);
    out += ",\"nees_position_mean\":" + number(r.nees_position_mean, 4) +
           ",\"nees_position_samples\":" + std::to_string(r.nees_position_samples);
    out += ",\"nis_position_mean\":" + number(r.nis_position_mean, 4) +
           ",\"nis_velocity_mean\":" + number(r.nis_velocity_mean, 4) +
           ",\"nis_heading_mean\":" + number(r.nis_heading_mean, 4) +
           ",\"accel_clipped\":" + std::to_string(r.accel_clipped);
    out += ",\"battery_used_mah\":" + number(r.battery_used_mah, 1) +
           ",\"battery_charge_left\":" + number(r.battery_charge_left, 4) +
           ",\"battery_lowest_v\":" + number(r.battery_lowest_v, 3) +
           ",\"battery_cut_off\":" + std::string(r.battery_cut_off ? "true" : "false");
    out += ",\"failsafes\":[";
    for (size_t k = 0; k < r.failsafes.size(); ++k) {
        const FailsafeEvent& e = r.failsafes[k];
        out += std::string(k ? "," : "") + "{\"t_s\":" + number(e.time_s) + ",\"condition\":" +
               json_string(e.condition) + ",\"action\":" + json_string(e.action) + "}";
    }
    out += "]";
    if (r.can.planned) {
        out += ",\"can_frames_delivered\":" + std::to_string(r.can.delivered) +
               ",\"can_frames_dropped\":" + std::to_string(r.can.dropped) +
               ",\"can_frames_corrupted_retransmitted\":" + std::to_string(r.can.corrupted_retransmitted) +
               ",\"can_frames_corrupted_delivered\":" + std::to_string(r.can.corrupted_delivered) +
               ",\"can_frames_flushed_bus_off\":" + std::to_string(r.can.flushed_bus_off) +
               ",\"can_babble_frames\":" + std::to_string(r.can.babble) +
               ",\"fc_can_abandoned_transfers\":" + std::to_string(r.can.fc_abandoned_transfers) +
               ",\"fc_can_bad_crc\":" + std::to_string(r.can.fc_bad_crc);
    }
    if (r.sensor_faults.planned) {
        const RunResult::SensorFaultFigures& f = r.sensor_faults;
        out += ",\"fault_fixes_lost\":" + std::to_string(f.fixes_lost) +
               ",\"fault_sonar_dropouts\":" + std::to_string(f.sonar_dropouts) +
               ",\"fault_sonar_spikes\":" + std::to_string(f.sonar_spikes) +
               ",\"camera_captures\":" + std::to_string(f.camera_captures) +
               ",\"camera_detections\":" + std::to_string(f.camera_detections) +
               ",\"fault_camera_missed\":" + std::to_string(f.camera_missed) +
               ",\"fault_camera_false\":" + std::to_string(f.camera_false);
    }
    if (r.stack_size_bytes > 0) {
        out += ",\"stack_high_water_bytes\":" + std::to_string(r.stack_high_water_bytes) +
               ",\"stack_size_bytes\":" + std::to_string(r.stack_size_bytes);
    }
    out += ",\"sim_time_s\":" + number(r.sim_time_s) + ",\"wall_time_s\":" + number(r.wall_time_s) +
           ",\"real_time_factor\":" + number(r.real_time_factor(), 2) + ",\"ticks\":" + std::to_string(r.ticks);
    out += "}";
    return out;
}

std::string format_batch_table(const std::vector<RunResult>& runs) {
    std::string out;
    char line[512];
    std::snprintf(line, sizeof(line), "%-8s %-8s %10s %10s %10s %10s %9s %8s %6s %8s  %s\n", "seed", "result",
                  "platform_m", "truck_m", "track_rms", "rms_near", "detect_s", "in_view", "aborts", "sim_s", "failure");
    out += line;
    std::vector<std::string> order;
    std::map<std::string, std::pair<int, int>> phase_counts;  // name -> (successes, runs)
    int successes = 0;
    for (const RunResult& r : runs) {
        std::snprintf(line, sizeof(line), "%-8llu %-8s %10s %10s %10s %10s %9s %8s %6s %8.1f  %s\n",
                      static_cast<unsigned long long>(r.seed), r.success ? "ok" : "FAILED",
                      number(r.platform_touchdown_error_m, 3).c_str(), number(r.truck_touchdown_offset_m, 3).c_str(),
                      number(r.tracking_rms_m, 3).c_str(), number(r.tracking_rms_near_m, 3).c_str(),
                      number(r.first_detection_to_touchdown_s, 1).c_str(), number(r.final_descent_in_view_fraction, 3).c_str(),
                      count_or_null(r.aborted_descents).c_str(), r.sim_time_s, r.failure_reason.c_str());
        out += line;
        successes += r.success ? 1 : 0;
        for (const PhaseResult& p : r.phases) {
            if (!phase_counts.count(p.name)) order.push_back(p.name);
            auto& c = phase_counts[p.name];
            c.first += p.success ? 1 : 0;
            c.second += 1;
        }
    }
    out += "success rate per phase:\n";
    for (const std::string& name : order) {
        const auto& c = phase_counts[name];
        std::snprintf(line, sizeof(line), "  %-18s %3d/%-3d %5.1f %%\n", name.c_str(), c.first, c.second,
                      c.second ? 100.0 * c.first / c.second : 0.0);
        out += line;
    }
    std::snprintf(line, sizeof(line), "  %-18s %3d/%-3zu %5.1f %%\n", "mission", successes, runs.size(),
                  runs.empty() ? 0.0 : 100.0 * successes / static_cast<double>(runs.size()));
    out += line;
    out += "outcomes:";
    for (const char* name : {"success", "safe", "crash", "flyaway", "airborne", "landed_armed"}) {
        long n = 0;
        for (const RunResult& r : runs) n += r.outcome == name ? 1 : 0;
        out += std::string(" ") + name + " " + std::to_string(n);
    }
    out += "\n";
    return out;
}

}  // namespace sitl
