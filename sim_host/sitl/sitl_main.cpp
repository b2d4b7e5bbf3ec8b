// dronecourse-sitl: flies the firmware in the simulator, headless and in lockstep by default.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "sim_host/can/capture.hpp"
#include "sim_host/report/sitl_report.hpp"
#include "sim_host/sitl/mission_run.hpp"
#include "sim_host/sitl/batch_progress.hpp"
#include "sim_host/sitl/options.hpp"
#include "sim_host/sitl/run_result.hpp"
#include "sim_host/sitl/sitl_vehicle.hpp"
#include "sim_host/world/sim_params.hpp"

namespace {

struct StdoutPrinter : core::Printer {
    void write(const char* text, size_t len) override { std::fwrite(text, 1, len, stdout); }
};

int usage_error(const std::string& message) {
    std::fprintf(stderr, "dronecourse-sitl: %s\n", message.c_str());
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    sitl::Options options;
    std::string error;
    if (!sitl::parse_options(argc, argv, options, error)) return usage_error(error);
    if (options.help) {
        std::fputs(sitl::usage_text(), stdout);
        return 0;
    }

    // --set: SIM_* names go to the simulator now, the rest to the firmware after boot.
    sim::SimConfig config;
    std::vector<std::pair<std::string, std::string>> firmware_sets;
    if (!sim::split_sets(options.sets, config, firmware_sets, error)) return usage_error(error);
    std::string invalid = sim::validate(config);
    if (!invalid.empty()) return usage_error(invalid);

    if (options.list_params) {
        // One namespace: the firmware's table as `param show` prints it, then the simulator's.
        sitl::VehicleSetup setup;
        setup.sim_config = config;
        sitl::SitlVehicle vehicle(setup);
        StdoutPrinter out;
        core::ParamRegistry& p = vehicle.firmware().params();
        for (size_t k = 0; k < p.size(); ++k) p.print(p.at(k), out);
        for (size_t k = 0; k < sim::sim_param_count(); ++k) {
            const sim::SimParamDef& d = sim::sim_param_table()[k];
            std::printf("  %-16s = %-10g [%g .. %g] %s: %s\n", d.name, d.get(config), static_cast<double>(d.min_value),
                        static_cast<double>(d.max_value), d.unit, d.description);
        }
        return 0;
    }

    simcan::CaptureOutput pcap, candump;
    if (!options.capture_path.empty() && !pcap.open(options.capture_path, error)) return usage_error(error);
    if (!options.candump_path.empty() && !candump.open(options.candump_path, error)) return usage_error(error);
    // With a capture on stdout, the human-readable output moves to stderr.
    std::FILE* report = (options.capture_path == "-" || options.candump_path == "-") ? stderr : stdout;

    // --report: made from the CSV log at the end (reading the log changes nothing in the flight).
    report::SitlReport flight_report;
    if (!flight_report.start(options.report_path, options.log_path, error)) return usage_error(error);
    options.log_path = flight_report.log_path();

    std::vector<sitl::RunResult> results;
    // A batch on a terminal shows how far it is; into a file or a pipe (a campaign's workers)
    // it says nothing extra.
    const uint32_t runs = options.batch > options.shard_index
                            ? (options.batch - options.shard_index + options.shard_count - 1) / options.shard_count
                            : 0;
    sitl::BatchProgress progress(runs, options.batch > 1 && isatty(fileno(stderr)) ? stderr : nullptr);
    for (uint32_t k = 0; k < options.batch; ++k) {
        if (k % options.shard_count != options.shard_index) continue;
        sitl::RunSettings settings;
        settings.options = options;
        settings.seed = options.seed + k;
        settings.sim_config = config;
        settings.firmware_sets = firmware_sets;
        settings.pcap = pcap.file();
        settings.candump = candump.file();
        settings.progress = options.batch == 1 && !options.json ? report : nullptr;
        sitl::RunResult result;
        try {
            result = sitl::fly(settings);
        } catch (const sitl::SetupError& e) {
            return usage_error(e.what());
        }
        progress.clear();
        if (options.json) {
            std::fprintf(report, "%s\n", sitl::format_json(result).c_str());
        } else if (options.batch == 1) {
            std::fputs(sitl::format_summary(result).c_str(), report);
        } else {
            std::fprintf(report, "seed %llu: %s%s%s\n", static_cast<unsigned long long>(result.seed),
                         result.success ? "ok" : "FAILED - ", "", result.success ? "" : result.failure_reason.c_str());
        }
        std::fflush(report);
        if (!flight_report.finish(sitl::format_json(result), error)) return usage_error(error);
        results.push_back(result);
        progress.done(result.success);
    }
    progress.finish();
    if (options.batch > 1 && !options.json) std::fputs(sitl::format_batch_table(results).c_str(), report);

    for (const sitl::RunResult& r : results) {
        if (!r.success) return 1;
    }
    return 0;
}
