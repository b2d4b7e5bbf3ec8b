#include "sim_host/report/flight_page.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <cstdlib>

#include "firmware/msg/mission_phase.hpp"
#include "sim_host/report/page_template.hpp"
#include "sim_host/sitl/run_result.hpp"

namespace report {

namespace {

// The log's columns the page reads (plots.js, scene.js); a log without one has nulls there.
const char* const kColumns[] = {
    "t_s", "phase", "x", "y", "z", "vx", "vy", "vz", "roll", "pitch", "yaw",
    "est_x", "est_y", "est_z", "est_roll", "est_pitch", "est_yaw", "sonar_m", "gimbal_pitch", "gimbal_yaw",
    "truck_vx", "truck_vy", "trk_x", "trk_y", "trk_z", "bed_x", "bed_y", "bed_z", "bed_rel_speed",
    "err_tilt", "err_yaw", "err_pos", "err_vel"};

// The waypoints' acceptance radius drawn around them: the default POS_ACCEPT_RAD (the log does
// not carry parameters).
constexpr double kAcceptanceRadiusM = 2.0;

std::string field(const CsvTable& log, size_t row, int column) {
    if (column < 0 || row >= log.rows.size()) return "null";
    return json_number(log.rows[row][static_cast<size_t>(column)]);
}

std::string first_row_point(const CsvTable& log, const std::string& prefix) {
    return "[" + field(log, 0, log.column(prefix + "_x")) + "," + field(log, 0, log.column(prefix + "_y")) + "," +
           field(log, 0, log.column(prefix + "_z")) + "]";
}

// Runs of equal phase over every row: [{name, start_s, end_s}], each ending where the next starts.
std::string phases(const CsvTable& log) {
    const int t = log.column("t_s");
    const int ph = log.column("phase");
    if (t < 0 || ph < 0 || log.rows.empty()) return "[]";
    std::string out = "[";
    auto close = [&](const std::string& name, const std::string& from, const std::string& to) {
        if (out.size() > 1) out += ",";
        out += "{\"name\":" + sitl::json_string(name) + ",\"start_s\":" + json_number(from) + ",\"end_s\":" + json_number(to) + "}";
    };
    std::string current = log.rows[0][static_cast<size_t>(ph)];
    std::string start = log.rows[0][static_cast<size_t>(t)];
    for (const std::vector<std::string>& row : log.rows) {
        const std::string& p = row[static_cast<size_t>(ph)];
        if (p == current) continue;
        close(msg::phase_name(static_cast<msg::MissionPhase>(std::atoi(current.c_str()))), start, row[static_cast<size_t>(t)]);
        current = p;
        start = row[static_cast<size_t>(t)];
    }
    close(msg::phase_name(static_cast<msg::MissionPhase>(std::atoi(current.c_str()))), start,
          log.rows.back()[static_cast<size_t>(t)]);
    return out + "]";
}

}  // namespace

std::string flight_page_data(const CsvTable& log, const std::string& summary_json, const std::string& source) {
    const size_t rows = log.rows.size();
    const size_t stride = rows <= kMaxFlightSamples ? 1 : (rows + kMaxFlightSamples - 1) / kMaxFlightSamples;
    std::string out = "{\"kind\":\"flight\",\"source\":" + sitl::json_string(source) + ",\"rows\":" + std::to_string(rows) +
                      ",\"stride\":" + std::to_string(stride) + ",\"phase_names\":[";
    for (int p = 0; p <= static_cast<int>(msg::MissionPhase::Failsafe); ++p) {
        out += std::string(p ? "," : "") + sitl::json_string(msg::phase_name(static_cast<msg::MissionPhase>(p)));
    }
    out += "],\"phases\":" + phases(log) + ",\"columns\":{";
    bool first_column = true;
    for (const char* name : kColumns) {
        const int c = log.column(name);
        out += std::string(first_column ? "" : ",") + "\"" + name + "\":[";
        first_column = false;
        for (size_t r = 0; r < rows; r += stride) out += (r ? "," : "") + field(log, r, c);
        out += "]";
    }
    out += "},\"waypoints\":[";
    for (int k = 1; log.column("wp" + std::to_string(k) + "_x") >= 0; ++k) {
        out += (k > 1 ? "," : "") + first_row_point(log, "wp" + std::to_string(k));
    }
    char radius[32];
    std::snprintf(radius, sizeof radius, "%.3f", kAcceptanceRadiusM);
    out += "],\"acceptance_radius_m\":" + std::string(radius) + ",\"platform\":" + first_row_point(log, "platform") +
           ",\"summary_text\":" + sitl::json_string(summary_json) + "}";
    return out;
}

bool write_flight_page(const std::string& csv_path, const std::string& summary_json, const std::string& html_path,
                       std::string& error) {
    if (!page_template_available()) {
        error =
            "this build has no report page (node_modules missing at configure time: run scripts/install-deps.sh and "
            "configure again)";
        return false;
    }
    CsvTable log;
    const auto needed = [](const std::string& name) {
        if (name == "phase" || name.rfind("platform_", 0) == 0 || name.rfind("wp", 0) == 0) return true;
        return std::any_of(std::begin(kColumns), std::end(kColumns), [&name](const char* c) { return name == c; });
    };
    if (!read_csv(csv_path, log, error, needed)) return false;
    if (log.column("t_s") < 0) {
        error = "'" + csv_path + "' is not a dronecourse-sitl --log file (no t_s column)";
        return false;
    }
    return write_text_file(html_path, page_with_data(flight_page_data(log, summary_json, csv_path)), error);
}

}  // namespace report
