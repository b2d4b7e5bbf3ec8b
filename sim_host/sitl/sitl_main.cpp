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
#include "sim_host/sitl/batch_workers.hpp"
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
    // The batch's runs k = 0..batch-1 (seed + k) this process flies: every shard_count-th from
    // shard_index.
    std::vector<uint32_t> mine;
    for (uint32_t k = options.shard_index; k < options.batch; k += options.shard_count) mine.push_back(k);
    // A batch on a terminal shows how far it is; into a file or a pipe (a campaign's workers)
    // it says nothing extra.
    sitl::BatchProgress progress(static_cast<uint32_t>(mine.size()),
                                 options.batch > 1 && isatty(fileno(stderr)) ? stderr : nullptr);
    auto settings_of = [&](uint32_t k) {
        sitl::RunSettings settings;
        settings.options = options;
        settings.seed = options.seed + k;
        settings.sim_config = config;
        settings.firmware_sets = firmware_sets;
        settings.pcap = pcap.file();
        settings.candump = candump.file();
        settings.progress = options.batch == 1 && !options.json ? report : nullptr;
        return settings;
    };
    // What is printed for a run, the same whichever process flew it.
    auto printed = [&](const sitl::RunResult& result) {
        if (options.json) return sitl::format_json(result) + "\n";
        if (options.batch == 1) return sitl::format_summary(result);
        return "seed " + std::to_string(result.seed) + ": " + (result.success ? "ok" : "FAILED - " + result.failure_reason) +
               "\n";
    };
    auto reported = [&](const std::string& text, const sitl::RunResult& row) {
        progress.clear();
        std::fputs(text.c_str(), report);
        std::fflush(report);
        results.push_back(row);
        progress.done(row.success);
    };
    const uint32_t jobs = options.jobs > 0 ? options.jobs : sitl::online_cores();
    if (mine.size() > 1 && jobs > 1) {
        // Each run in a process of its own, N at a time; printed in the runs' order.
        const sitl::BatchError failed = sitl::run_batch_workers(
            static_cast<uint32_t>(mine.size()), jobs,
            [&](uint32_t run, sitl::BatchReport& out, std::string& why) {
                try {
                    out.row = sitl::fly(settings_of(mine[run]));
                } catch (const sitl::SetupError& e) {
                    why = e.what();
                    return false;
                }
                out.printed = printed(out.row);
                return true;
            },
            [&](uint32_t, const sitl::BatchReport& r) { reported(r.printed, r.row); });
        if (failed.setup) return usage_error(failed.error);
        if (!failed.error.empty()) {
            // A run that cannot be reported is a failed run, not bad usage.
            progress.clear();
            std::fprintf(stderr, "dronecourse-sitl: %s\n", failed.error.c_str());
            return 1;
        }
    } else {
        for (uint32_t k : mine) {
            sitl::RunResult result;
            try {
                result = sitl::fly(settings_of(k));
            } catch (const sitl::SetupError& e) {
                return usage_error(e.what());
            }
            reported(printed(result), result);
            if (!flight_report.finish(sitl::format_json(result), error)) return usage_error(error);
        }
    }
    progress.finish();
    if (options.batch > 1 && !options.json) std::fputs(sitl::format_batch_table(results).c_str(), report);

    for (const sitl::RunResult& r : results) {
        if (!r.success) return 1;
    }
    return 0;
}
