// dronecourse-report: the report pages from files a run or a campaign left behind.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "sim_host/report/campaign_page.hpp"
#include "sim_host/report/flight_page.hpp"

namespace {

const char* const kUsage =
    "usage: dronecourse-report flight RUN.csv SUMMARY.json OUT.html\n"
    "       dronecourse-report campaign OUT.html RUNS.jsonl...\n"
    "flight: a dronecourse-sitl --log CSV and its --json summary line to one self-contained page\n"
    "  (3D view, time plots with the mission phases, summary); dronecourse-sitl --report does the same.\n"
    "campaign: JSON-line files (--batch --json output, a condition per file unless a line names its\n"
    "  \"condition\") to the campaign page: success per condition, histograms of touchdown errors and times.\n";

int fail(const std::string& message) {
    std::fprintf(stderr, "dronecourse-report: %s\n", message.c_str());
    return 2;
}

// The summary: the first non-blank line of the file (a --json run prints one).
bool read_summary(const std::string& path, std::string& out, std::string& error) {
    std::ifstream in(path);
    if (!in) {
        error = "cannot read '" + path + "': " + std::strerror(errno);
        return false;
    }
    while (std::getline(in, out)) {
        if (out.find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    error = "'" + path + "' holds no summary line";
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    std::string error;
    if (args.size() == 4 && args[0] == "flight") {
        std::string summary;
        if (!read_summary(args[2], summary, error) || !report::write_flight_page(args[1], summary, args[3], error)) {
            return fail(error);
        }
        return 0;
    }
    if (args.size() >= 3 && args[0] == "campaign") {
        if (!report::write_campaign_page({args.begin() + 2, args.end()}, args[1], error)) return fail(error);
        return 0;
    }
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
        std::fputs(kUsage, stdout);
        return 0;
    }
    std::fputs(kUsage, stderr);
    return 2;
}
