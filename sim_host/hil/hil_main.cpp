// dronecourse-hil: the cross-compiled flight binary on an emulated Cortex-M4 (QEMU mps2-an386)
// flies the simulated mission; its CAN link (SLCAN on UART1) is bridged onto the virtual bus and
// the board follows the simulator's time (lockstep), so a seed gives the same flight every time.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sim_host/can/capture.hpp"
#include "sim_host/hil/hil_csv.hpp"
#include "sim_host/hil/hil_ulog.hpp"
#include "sim_host/hil/hil_vehicle.hpp"
#include "sim_host/sitl/mission_run.hpp"
#include "sim_host/sitl/options.hpp"
#include "sim_host/sitl/referee.hpp"
#include "sim_host/sitl/run_result.hpp"
#include "sim_host/world/sim_params.hpp"

namespace {

// SIGINT or SIGTERM: the flight stops where it is, and the summary and the board's counters are
// still printed (and QEMU killed) on the way out.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_interrupt(int) { g_interrupted = 1; }

int usage_error(const std::string& message) {
    std::fprintf(stderr, "dronecourse-hil: %s\n", message.c_str());
    return 2;
}

// The board's parameters as its console lists them ("* NAME = VALUE [MIN .. MAX] ..."): the
// referee judges the waypoints the board flies, whatever --set or a saved store made of them.
std::map<std::string, double> board_params(simhil::HilVehicle& v, const char* pattern) {
    std::map<std::string, double> out;
    // Up to the prompt after the listing: a prompt still on its way would pass for the answer
    // to the next line typed (the start command, which must take effect before the first tick).
    std::string listing = v.ask(std::string("param show ") + pattern, "nsh> ");
    size_t at = 0;
    while (at < listing.size()) {
        size_t end = listing.find('\n', at);
        if (end == std::string::npos) end = listing.size();
        std::string line = listing.substr(at, end - at);
        at = end + 1;
        char mark = 0;
        char name[17] = {};
        double value = 0;
        if (std::sscanf(line.c_str(), "%c %16s = %lf", &mark, name, &value) == 3 && (mark == ' ' || mark == '*')) {
            out[name] = value;
        }
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    simhil::HilSetup setup;
    std::vector<const char*> rest{argv[0]};
    bool print_top = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--top") == 0) {
            print_top = true;
        } else if (std::strcmp(argv[i], "--can-link") == 0) {
            if (i + 1 >= argc) return usage_error("--can-link needs a value (ethernet or slcan)");
            const std::string link = argv[++i];
            if (link != "ethernet" && link != "slcan") return usage_error("--can-link: ethernet or slcan, not '" + link + "'");
            setup.ethernet = link == "ethernet";
        } else if (std::strcmp(argv[i], "--firmware") == 0 || std::strcmp(argv[i], "--qemu") == 0) {
            if (i + 1 >= argc) return usage_error(std::string(argv[i]) + " needs a value");
            (std::strcmp(argv[i], "--firmware") == 0 ? setup.firmware : setup.qemu) = argv[i + 1];
            ++i;
        } else {
            rest.push_back(argv[i]);
        }
    }
    sitl::Options options;
    std::string error;
    if (!sitl::parse_options(static_cast<int>(rest.size()), rest.data(), options, error)) return usage_error(error);
    if (options.help) {
        std::printf(
            "usage: dronecourse-hil --firmware FILE.elf [--qemu PATH] [--top] [--can-link ethernet|slcan]\n"
            "       [the options of dronecourse-sitl]\n"
            "--top prints the board's task timing (its `top`) after the flight, on stderr.\n"
            "--can-link: the board's CAN bus on its LAN9118 Ethernet (the default: a tick's frames in one packet\n"
            "each way) or as SLCAN lines on UART1 (a byte at a time, ~0.3x real time); its traffic on stderr.\n"
            "--realtime [--speed F] paces the flight at F times real time (a ground station's clock).\n"
            "--mavlink udp:HOST:PORT bridges the board's MAVLink UART (UART2) to a ground station there, one\n"
            "frame a datagram, answering whoever last sent to it; --no-start leaves the start to it.\n"
            "--ulog: the board's own logger writes it, through QEMU's semihosting into the file.\n"
            "--log: the truth and the IMU, fix and magnetometer samples sent to the board.\n%s",
            sitl::usage_text());
        return 0;
    }
    if (setup.firmware.empty()) return usage_error("--firmware FILE.elf is required (the mps2-an386 flight binary)");
    if (options.batch > 1) return usage_error("--batch is not supported by the HIL (one board, one flight)");
    if (!sim::split_sets(options.sets, setup.sim_config, setup.firmware_sets, error)) return usage_error(error);
    simcan::CaptureOutput pcap, candump;
    if (!options.capture_path.empty() && !pcap.open(options.capture_path, error)) return usage_error(error);
    if (!options.candump_path.empty() && !candump.open(options.candump_path, error)) return usage_error(error);
    setup.pcap = pcap.file();
    setup.candump = candump.file();
    setup.seed = options.seed;
    // Only links asked for: a HIL run is headless, whatever --realtime would open in the SITL
    // (there --realtime only paces the flight).
    setup.mavlink = options.mavlink;
    // The board's own logger writes the ULog, by semihosting (QEMU's, enabled only for this).
    std::unique_ptr<simhil::HilUlog> ulog;
    if (!options.ulog_path.empty()) {
        ulog = std::make_unique<simhil::HilUlog>();
        if (!ulog->prepare(options.ulog_path, setup, error)) return usage_error(error);
    }
    simhil::HilCsv log;
    if (!options.log_path.empty() && !log.open(options.log_path, error)) return usage_error(error);

    std::FILE* report = (options.capture_path == "-" || options.candump_path == "-") ? stderr : stdout;
    auto wall_start = std::chrono::steady_clock::now();
    std::unique_ptr<simhil::HilVehicle> vehicle;
    try {
        vehicle = std::make_unique<simhil::HilVehicle>(setup);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dronecourse-hil: %s\n", e.what());
        return 2;
    }
    simhil::HilVehicle& v = *vehicle;
    if (ulog && !ulog->start(v, options.seed, sitl::mission_name(options.mission), error)) {
        std::fprintf(stderr, "dronecourse-hil: %s\n", error.c_str());
        return 2;
    }

    std::map<std::string, double> params = board_params(v, "TRJ_*");
    for (const auto& kv : board_params(v, "POS_ACCEPT_RAD")) params.insert(kv);
    sitl::RefereeConfig rc = sitl::referee_config([&params](const char* name, double& value) {
        auto it = params.find(name);
        if (it == params.end()) return false;
        value = it->second;
        return true;
    });
    rc.outcome = setup.sim_config.outcome;
    const bool needs_waypoints =
        options.mission == sitl::MissionKind::Full || options.mission == sitl::MissionKind::Waypoints;
    if (rc.waypoints.empty() && needs_waypoints) {
        std::fprintf(stderr, "dronecourse-hil: the board listed no waypoint parameters (TRJ_WP*)\n");
        return 2;
    }
    sitl::Referee referee(options.mission, rc);
    // --no-start: the board waits on the ground for its ground station (arm, take-off,
    // MAV_CMD_MISSION_START) or for a line typed on its console.
    if (!options.no_start && !v.command(sitl::start_command(options.mission))) {
        std::fprintf(stderr, "dronecourse-hil: the board did not answer '%s'\n", sitl::start_command(options.mission));
        return 2;
    }
    double limit = options.time_limit_s > 0 ? options.time_limit_s : sitl::default_time_limit_s(options.mission);
    double finish_at = -1;
    bool timed_out = false;
    std::string failure;
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    bool interrupted = false;
    // --realtime [--speed F]: the lockstep runs faster than real time on the Ethernet link, so a
    // ground station watching it sees its clock; the ticks are held back, never their content.
    const auto paced_from = std::chrono::steady_clock::now();
    const double paced_sim_s = v.sim().time_s();
    try {
        for (;;) {
            if (g_interrupted != 0) {
                interrupted = true;
                break;
            }
            v.tick();
            const sim::Simulation& sim = v.sim();
            if (options.realtime) {
                std::this_thread::sleep_until(paced_from + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                               std::chrono::duration<double>((sim.time_s() - paced_sim_s) / options.speed)));
            }
            sitl::RefereeInput in = sitl::truth_input(sim, v.armed());
            cyphal::TargetEstimate track;
            if (v.target_estimate(track) && track.valid) {
                in.tracker_valid = true;
                in.tracker_position_ned = Eigen::Vector3d(track.position_m[0], track.position_m[1], track.position_m[2]);
            }
            referee.observe(in);
            log.write(in, sim);
            if (finish_at < 0 && (referee.finished() || referee.failed())) finish_at = in.t_s + 1.0;
            if (finish_at >= 0 && in.t_s >= finish_at) break;
            if (in.t_s >= limit) {
                timed_out = true;
                break;
            }
        }
    } catch (const std::runtime_error& e) {
        failure = e.what();
    }
    // Closed before the summary, as the SITL does; a ULog that lost anything fails the run.
    bool ulog_ok = true;
    if (ulog && failure.empty() && !ulog->finish(v, error)) {
        std::fprintf(stderr, "dronecourse-hil: %s\n", error.c_str());
        ulog_ok = false;
    } else if (ulog && !failure.empty()) {
        std::fprintf(stderr, "dronecourse-hil: ULog '%s' left unfinished: the board stopped answering\n",
                     options.ulog_path.c_str());
    }
    sitl::RunResult r;
    r.seed = options.seed;
    r.mission = options.mission;
    referee.fill(r, timed_out);
    if (!failure.empty() || interrupted) {
        r.success = false;
        r.failure_reason = interrupted ? "interrupted" : failure;
    }
    r.sim_time_s = v.sim().time_s();
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    r.ticks = v.steps();
    if (failure.empty()) {
        // The board's own measure of its stack (painted at reset), now that every task has run
        // through the whole flight.
        // Each answer is read up to the prompt after it, so the next one starts clean.
        auto answer_of = [&v](const char* command) {
            std::string text = v.ask(command, "nsh> ", 10.0);
            return text.substr(0, text.rfind("nsh> "));
        };
        std::string answer = answer_of("board");
        unsigned high = 0, size = 0;
        size_t at = answer.find("main stack: high water ");
        if (at != std::string::npos && std::sscanf(answer.c_str() + at, "main stack: high water %u of %u", &high, &size) == 2) {
            r.stack_high_water_bytes = high;
            r.stack_size_bytes = size;
        }
        // The board's own count of its CAN link (packets, losses, the most frames in one packet).
        const size_t link_line = answer.find("CAN link:");
        if (link_line != std::string::npos) {
            std::fprintf(stderr, "board: %s\n", answer.substr(link_line, answer.find('\n', link_line) - link_line).c_str());
        }
        // Every task's mean and worst run time over the flight, as the board measured them.
        if (print_top) std::fputs(answer_of("top").c_str(), stderr);
        // The board's own side of the ground-station link (its `mavlink` counters).
        if (v.mavlink()) std::fputs(answer_of("mavlink").c_str(), stderr);
    }
    std::fprintf(stderr, "%s\n", v.link_report().c_str());
    if (const simhil::MavlinkBridge* bridge = v.mavlink()) {
        const mavlink::ParserCounters& bad = bridge->from_board();
        std::fprintf(stderr,
                     "mavlink bridge: %llu frames to the ground station, %llu bytes to the board (%llu lost); from the "
                     "board dropped: %lu bad checksum, %lu cut short, %lu noise bytes\n",
                     static_cast<unsigned long long>(bridge->counters().frames_to_ground),
                     static_cast<unsigned long long>(bridge->counters().bytes_to_board),
                     static_cast<unsigned long long>(bridge->counters().bytes_lost_to_board),
                     static_cast<unsigned long>(bad.bad_crc), static_cast<unsigned long>(bad.truncated),
                     static_cast<unsigned long>(bad.noise_bytes));
    }
    std::fputs(options.json ? (sitl::format_json(r) + "\n").c_str() : sitl::format_summary(r).c_str(), report);
    if (!ulog_ok) return 2;
    return r.success ? 0 : 1;
}
