#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sitl {

enum class MissionKind { Full,
                         Waypoints,
                         SonarLanding,
                         TargetFollowing,
                         Hover };

const char* mission_name(MissionKind kind);

struct Options {
    MissionKind mission = MissionKind::Full;
    uint64_t seed = 1;
    uint32_t batch = 1;
    // --shard K/N: of the batch's runs k = 0..batch-1 (seed + k), only those with k % N == K-1,
    // so N machines given the same command line and K = 1..N fly the batch between them.
    uint32_t shard_index = 0;  // K - 1
    uint32_t shard_count = 1;
    // --jobs N: a batch's runs N at a time, each in its own process (0: every core online).
    uint32_t jobs = 0;
    std::vector<std::pair<std::string, std::string>> sets;  // --set NAME=VALUE, in order
    double time_limit_s = 0;                                // 0: the mission's own default
    std::string log_path;
    std::string report_path;              // --report: the flight's HTML page (sim_host/report/)
    std::string ulog_path;                // --ulog FILE.ulg: the firmware's ULog
    std::string capture_path;             // pcap, "-" for stdout
    std::string candump_path;             // candump -L, "-" for stdout
    std::string can_backend = "virtual";  // or "socketcan:IFACE"
    bool vehicle_bus = false;             // IMU, fix and motors over CAN as on the HIL board
    bool realtime = false;
    double speed = 1.0;  // with realtime: simulated seconds per wall second (--speed)
    // --mavlink udp:HOST:PORT, in order; with --realtime or --console and none given, the ground
    // station's usual udp:127.0.0.1:14550 (as PX4's SITL); --mavlink off: none at all.
    std::vector<std::string> mavlink;
    bool mavlink_off = false;
    bool no_start = false;  // --no-start: no start command typed; a ground station (or person) starts it
    bool console = false;
    bool json = false;
    bool help = false;
    bool list_params = false;  // --params: print the firmware's and the simulator's parameters
};

// Parses argv; on failure returns false with a one-line message naming the offending word.
bool parse_options(int argc, const char* const* argv, Options& out, std::string& error);

// The MAVLink links a run opens: what --mavlink gave, else the default of an interactive run.
std::vector<std::string> mavlink_links(const Options& options);

const char* usage_text();

}  // namespace sitl
