#include "sim_host/replay/estimator_replay.hpp"

#include <cstring>
#include <memory>

#include "firmware/core/params.hpp"
#include "firmware/modules/estimator/estimator_module.hpp"
#include "sim_host/replay/csv_table.hpp"
#include "sim_host/world/compass_calibration.hpp"
#include "sim_host/world/sim_params.hpp"

namespace replay {
namespace {

class RowClock : public hal::Clock {
public:
    uint64_t now_us() const override { return now_; }
    uint64_t profile_ns() const override { return 0; }
    uint64_t now_ = 0;
};

struct Columns {
    int t = -1, imu_t = -1, gyro = -1, acc = -1, fix_t = -1, fix_valid = -1, fix_p = -1, fix_v = -1,
        fix_pos_std = -1, fix_vel_std = -1, mag_t = -1, mag = -1, est_q = -1, est_p = -1;
};

bool find_columns(const CsvReader& csv, Columns& c, std::string& error) {
    struct Need {
        int* slot;
        const char* name;
    } needs[] = {{&c.t, "t_s"}, {&c.imu_t, "imu_t_us"}, {&c.gyro, "gyro_x"}, {&c.acc, "acc_x"}, {&c.fix_t, "fix_t_us"}, {&c.fix_valid, "fix_valid"}, {&c.fix_p, "fix_x"}, {&c.fix_v, "fix_vx"}, {&c.fix_pos_std, "fix_pos_std"}, {&c.fix_vel_std, "fix_vel_std"}, {&c.mag_t, "mag_t_us"}, {&c.mag, "mag_x"}, {&c.est_q, "est_q_w"}, {&c.est_p, "est_x"}};
    for (const Need& n : needs) {
        *n.slot = csv.column(n.name);
        if (*n.slot < 0) {
            error = std::string("the log has no column '") + n.name + "' (a log from dronecourse-sitl --log)";
            return false;
        }
    }
    return true;
}

// Three consecutive columns from first as floats, read back from their "%.9g" text.
void read3(const CsvReader& csv, int first, float out[3]) {
    for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(csv.number(first + i));
}

std::string format9(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
    return buf;
}

std::string format4(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", static_cast<double>(v));
    return buf;
}

bool apply_sets(core::ParamRegistry& params, const std::vector<std::pair<std::string, std::string>>& sets,
                std::string& error) {
    sim::SimConfig config;
    std::vector<std::pair<std::string, std::string>> firmware;
    if (!sim::split_sets(sets, config, firmware, error)) return false;
    // The flight's own settings, the compass calibration the SITL applied first; parameters of
    // other modules are none of the estimator's business and are skipped.
    for (const auto& [name, value] : sim::with_compass_calibration(config.magnetometer, firmware)) {
        if (!params.find(name.c_str()).valid()) continue;
        if (params.set_from_text(name.c_str(), value.c_str()) != core::ParamSetResult::Ok) {
            error = "parameter " + name + " refused the value '" + value + "'";
            return false;
        }
    }
    return true;
}

}  // namespace

bool replay_estimator(const std::string& log_path, const std::vector<std::pair<std::string, std::string>>& sets,
                      std::FILE* out, ReplayResult& result, std::string& error) {
    CsvReader csv;
    if (!csv.open(log_path, error)) return false;
    Columns c;
    if (!find_columns(csv, c, error)) return false;

    // The estimator's own world: its input and output topics, its parameters, a clock at the row.
    auto topics = std::make_unique<modules::FlightTopics>();
    auto params = std::make_unique<core::ParamRegistry>();
    RowClock clock;
    auto est = std::make_unique<estimator::EstimatorModule>(modules::ModuleContext{*topics, *params, clock});
    if (!est->init()) {
        error = "the estimator's parameters could not be registered";
        return false;
    }
    if (!apply_sets(*params, sets, error)) return false;

    if (out) std::fputs("t_s,est_x,est_y,est_z,est_vx,est_vy,est_vz,est_q_w,est_q_x,est_q_y,est_q_z\n", out);
    unsigned long long last_imu = 0, last_fix = 0, last_mag = 0;
    while (csv.next()) {
        ++result.rows;
        clock.now_ = static_cast<uint64_t>(csv.number(c.t) * 1e6 + 0.5);
        if (!csv.empty(c.imu_t) && csv.integer(c.imu_t) != last_imu) {
            last_imu = csv.integer(c.imu_t);
            msg::SensorImu m;
            m.timestamp_us = last_imu;
            read3(csv, c.gyro, m.gyro_rad_s);
            read3(csv, c.acc, m.accel_m_s2);
            topics->sensor_imu.publish(m);
        }
        if (!csv.empty(c.fix_t) && csv.integer(c.fix_t) != last_fix) {
            last_fix = csv.integer(c.fix_t);
            msg::SensorPositionFix m;
            m.timestamp_us = last_fix;
            m.valid = csv.integer(c.fix_valid) != 0;
            read3(csv, c.fix_p, m.position_m);
            read3(csv, c.fix_v, m.velocity_m_s);
            m.position_std_m = static_cast<float>(csv.number(c.fix_pos_std));
            m.velocity_std_m_s = static_cast<float>(csv.number(c.fix_vel_std));
            topics->sensor_position_fix.publish(m);
        }
        if (!csv.empty(c.mag_t) && csv.integer(c.mag_t) != last_mag) {
            last_mag = csv.integer(c.mag_t);
            msg::SensorMag m;
            m.timestamp_us = last_mag;
            read3(csv, c.mag, m.field_gauss);
            topics->sensor_mag.publish(m);
        }
        est->update();
        if (topics->vehicle_attitude.generation() == 0 || topics->vehicle_local_position.generation() == 0) continue;
        const msg::VehicleAttitude& a = topics->vehicle_attitude.latest();
        const msg::VehicleLocalPosition& p = topics->vehicle_local_position.latest();
        if (out) {
            std::fprintf(out, "%s", csv.field(c.t).c_str());
            for (float v : p.position_m) std::fprintf(out, ",%.4f", static_cast<double>(v));
            for (float v : p.velocity_m_s) std::fprintf(out, ",%.4f", static_cast<double>(v));
            for (float v : a.q) std::fprintf(out, ",%.9g", static_cast<double>(v));
            std::fputc('\n', out);
        }
        if (csv.empty(c.est_q)) continue;
        ++result.compared;
        std::string diff;
        for (int i = 0; i < 4 && diff.empty(); ++i) {
            if (format9(a.q[i]) != csv.field(c.est_q + i)) {
                diff = "est_q[" + std::to_string(i) + "] " + format9(a.q[i]) + " vs " + csv.field(c.est_q + i);
            }
        }
        for (int i = 0; i < 3 && diff.empty(); ++i) {
            if (format4(p.position_m[i]) != csv.field(c.est_p + i)) {
                diff = "est position[" + std::to_string(i) + "] " + format4(p.position_m[i]) + " vs " +
                       csv.field(c.est_p + i);
            }
        }
        if (diff.empty()) {
            ++result.identical;
        } else if (result.first_difference.empty()) {
            result.first_difference = "row " + std::to_string(csv.row()) + " (t " + csv.field(c.t) + " s): " + diff;
        }
    }
    return true;
}

}  // namespace replay
