#include "sim_host/sitl/options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace sitl {
namespace {

bool parse_u64(const char* text, uint64_t& out) {
    if (text == nullptr || *text == '\0' || *text == '-') return false;
    char* end = nullptr;
    errno = 0;
    unsigned long long v = std::strtoull(text, &end, 10);
    if (*end != '\0' || errno == ERANGE) return false;
    out = v;
    return true;
}

bool parse_seconds(const char* text, double& out) {
    if (text == nullptr || *text == '\0') return false;
    char* end = nullptr;
    double v = std::strtod(text, &end);
    if (*end != '\0' || !std::isfinite(v) || v <= 0) return false;
    out = v;
    return true;
}

// "K/N" with 1 <= K <= N.
bool parse_shard(const char* text, uint32_t& index, uint32_t& count) {
    const char* slash = std::strchr(text, '/');
    if (slash == nullptr) return false;
    const std::string k(text, slash);
    uint64_t kk = 0, nn = 0;
    if (!parse_u64(k.c_str(), kk) || !parse_u64(slash + 1, nn)) return false;
    if (nn == 0 || nn > 100000 || kk == 0 || kk > nn) return false;
    index = static_cast<uint32_t>(kk - 1);
    count = static_cast<uint32_t>(nn);
    return true;
}

}  // namespace

const char* mission_name(MissionKind kind) {
    switch (kind) {
        case MissionKind::Full: return "full";
        case MissionKind::Waypoints: return "waypoints";
        case MissionKind::SonarLanding: return "sonar_landing";
        case MissionKind::TargetFollowing: return "target_following";
        case MissionKind::Hover: return "hover";
    }
    return "?";
}

const char* usage_text() {
    return "usage: dronecourse-sitl [--mission full|waypoints|sonar_landing|target_following|hover]\n"
           "                        [--seed N] [--batch N [--shard K/N] [--jobs N]] [--set NAME=VALUE]... [--time-limit SECONDS]\n"
           "                        [--log FILE.csv] [--ulog FILE.ulg] [--report FILE.html] [--capture FILE.pcap|-]\n"
           "                        [--candump FILE.log|-]\n"
           "                        [--can virtual|socketcan:IFACE] [--vehicle-bus] [--realtime] [--console] [--json]\n"
           "                        [--mavlink udp:HOST:PORT|off]... [--speed FACTOR] [--no-start]\n"
           "Flies the mission in the simulator (headless, lockstep, as fast as the CPU allows) and prints\n"
           "a summary. Exit status: 0 mission succeeded, 1 mission failed, 2 bad usage.\n"
           "--report writes one self-contained HTML page of the flight at its end: 3D view, time plots, summary.\n"
           "--params lists every parameter --set accepts (firmware and SIM_*), with range and unit.\n"
           "--batch N flies seeds SEED..SEED+N-1 (progress on a terminal's stderr); --shard K/N only every\n"
           "N-th of them from the K-th, so N machines share one batch; --json prints one line a run.\n"
           "--jobs N flies a batch's runs N at a time, each in a process of its own (default: every core);\n"
           "the output and every run are the same as with --jobs 1.\n"
           "--ulog writes the firmware's ULog (PX4's format: every topic, parameters, log lines).\n"
           "--vehicle-bus puts the IMU, position fix and motors on CAN too, as the HIL board has them.\n"
           "--set takes firmware (see `param show` on the console) and simulator (SIM_*) parameters.\n"
           "--mavlink opens a MAVLink 2 link to a ground station (repeat for several); --realtime and\n"
           "--console open udp:127.0.0.1:14550 unless --mavlink off. Headless runs have none by default.\n"
           "--speed paces a --realtime run at FACTOR times real time; --no-start leaves the start of the\n"
           "mission to the ground station (MAV_CMD_MISSION_START) or the console.\n";
}

bool parse_options(int argc, const char* const* argv, Options& out, std::string& error) {
    auto need_value = [&](int& i, const char* name) -> const char* {
        if (i + 1 >= argc) {
            error = std::string(name) + " needs a value";
            return nullptr;
        }
        return argv[++i];
    };
    // A count from 1 to `most` after the option at i.
    auto need_count = [&](int& i, const char* name, uint64_t most, uint32_t& count) {
        const char* v = need_value(i, name);
        if (!v) return false;
        uint64_t n = 0;
        if (!parse_u64(v, n) || n == 0 || n > most) {
            error = std::string(name) + " takes a count from 1 to " + std::to_string(most) + ", not '" + v + "'";
            return false;
        }
        count = static_cast<uint32_t>(n);
        return true;
    };
    for (int i = 1; i < argc; ++i) {
        const char* a = argv[i];
        if (std::strcmp(a, "--help") == 0 || std::strcmp(a, "-h") == 0) {
            out.help = true;
        } else if (std::strcmp(a, "--mission") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            const MissionKind kinds[] = {MissionKind::Full, MissionKind::Waypoints, MissionKind::SonarLanding,
                                         MissionKind::TargetFollowing, MissionKind::Hover};
            bool found = false;
            for (MissionKind k : kinds) {
                if (std::strcmp(v, mission_name(k)) == 0) {
                    out.mission = k;
                    found = true;
                }
            }
            if (!found) {
                error = std::string("unknown mission '") + v +
                        "' (full, waypoints, sonar_landing, target_following, hover)";
                return false;
            }
        } else if (std::strcmp(a, "--seed") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            if (!parse_u64(v, out.seed)) {
                error = std::string("--seed takes a non-negative integer, not '") + v + "'";
                return false;
            }
        } else if (std::strcmp(a, "--batch") == 0) {
            if (!need_count(i, a, 100000, out.batch)) return false;
        } else if (std::strcmp(a, "--jobs") == 0) {
            if (!need_count(i, a, 1024, out.jobs)) return false;
        } else if (std::strcmp(a, "--shard") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            if (!parse_shard(v, out.shard_index, out.shard_count)) {
                error = std::string("--shard takes K/N with 1 <= K <= N, not '") + v + "'";
                return false;
            }
        } else if (std::strcmp(a, "--set") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            const char* eq = std::strchr(v, '=');
            if (eq == nullptr || eq == v || eq[1] == '\0') {
                error = std::string("--set takes NAME=VALUE, not '") + v + "'";
                return false;
            }
            out.sets.emplace_back(std::string(v, eq), std::string(eq + 1));
        } else if (std::strcmp(a, "--time-limit") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            if (!parse_seconds(v, out.time_limit_s)) {
                error = std::string("--time-limit takes a positive number of seconds, not '") + v + "'";
                return false;
            }
        } else if (std::strcmp(a, "--log") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            out.log_path = v;
        } else if (std::strcmp(a, "--report") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            out.report_path = v;
        } else if (std::strcmp(a, "--ulog") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            out.ulog_path = v;
        } else if (std::strcmp(a, "--capture") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            out.capture_path = v;
        } else if (std::strcmp(a, "--candump") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            out.candump_path = v;
        } else if (std::strcmp(a, "--can") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            if (std::strcmp(v, "virtual") != 0 && (std::strncmp(v, "socketcan:", 10) != 0 || v[10] == '\0')) {
                error = std::string("--can takes virtual or socketcan:IFACE, not '") + v + "'";
                return false;
            }
            out.can_backend = v;
        } else if (std::strcmp(a, "--params") == 0) {
            out.list_params = true;
        } else if (std::strcmp(a, "--vehicle-bus") == 0) {
            out.vehicle_bus = true;
        } else if (std::strcmp(a, "--realtime") == 0) {
            out.realtime = true;
        } else if (std::strcmp(a, "--console") == 0) {
            out.console = true;
            out.realtime = true;  // a person types at human speed
        } else if (std::strcmp(a, "--mavlink") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            if (std::strcmp(v, "off") == 0) {
                out.mavlink_off = true;
            } else if (std::strncmp(v, "udp:", 4) == 0) {
                out.mavlink.emplace_back(v);
            } else {
                error = std::string("--mavlink takes udp:HOST:PORT or off, not '") + v + "'";
                return false;
            }
        } else if (std::strcmp(a, "--speed") == 0) {
            const char* v = need_value(i, a);
            if (!v) return false;
            char* end = nullptr;
            out.speed = std::strtod(v, &end);
            if (*v == '\0' || *end != '\0' || !(out.speed > 0.0 && out.speed <= 10000.0)) {
                error = std::string("--speed takes a factor in (0, 10000], not '") + v + "'";
                return false;
            }
            out.realtime = true;
        } else if (std::strcmp(a, "--no-start") == 0) {
            out.no_start = true;
        } else if (std::strcmp(a, "--json") == 0) {
            out.json = true;
        } else {
            error = std::string("unknown option '") + a + "' (try --help)";
            return false;
        }
    }
    if (out.batch > 1 && (out.console || !out.log_path.empty() || !out.ulog_path.empty() || !out.report_path.empty() ||
                          !out.capture_path.empty() || !out.candump_path.empty())) {
        error = "--batch cannot be combined with --console, --log, --ulog, --report, --capture or --candump";
        return false;
    }
    if (out.batch > 1 && !out.mavlink.empty()) {
        error = "--batch cannot be combined with --mavlink (one ground station, one vehicle)";
        return false;
    }
    if (out.mavlink_off && !out.mavlink.empty()) {
        error = "--mavlink off cannot be combined with --mavlink udp:...";
        return false;
    }
    if (out.capture_path == "-" && out.candump_path == "-") {
        error = "--capture - and --candump - cannot both write to standard output";
        return false;
    }
    return true;
}

std::vector<std::string> mavlink_links(const Options& options) {
    if (options.mavlink_off) return {};
    if (!options.mavlink.empty()) return options.mavlink;
    if (options.realtime || options.console) return {"udp:127.0.0.1:14550"};
    return {};
}

}  // namespace sitl
