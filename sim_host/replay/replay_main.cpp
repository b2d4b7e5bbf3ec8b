// dronecourse-replay LOG.csv [--set NAME=VALUE]... [--out FILE.csv]
// Replays a SITL flight log's raw sensor columns through the estimator and says whether its
// estimates come out as logged (exit 0: every row identical; 1: a difference, the first shown;
// 2: bad usage or an unreadable log). Give the flight's own --set list, so the estimator runs with
// the parameters (and compass calibration) it flew with; --out writes the replayed estimates, to
// judge a changed estimator on a recorded flight.
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "sim_host/replay/estimator_replay.hpp"

int main(int argc, char** argv) {
    std::string log, out_path;
    std::vector<std::pair<std::string, std::string>> sets;
    for (int i = 1; i < argc; ++i) {
        const char* a = argv[i];
        if (std::strcmp(a, "--set") == 0 && i + 1 < argc) {
            const char* v = argv[++i];
            const char* eq = std::strchr(v, '=');
            if (eq == nullptr || eq == v) {
                std::fprintf(stderr, "dronecourse-replay: --set takes NAME=VALUE, not '%s'\n", v);
                return 2;
            }
            sets.emplace_back(std::string(v, eq), std::string(eq + 1));
        } else if (std::strcmp(a, "--out") == 0 && i + 1 < argc) {
            out_path = argv[++i];
        } else if (a[0] != '-' && log.empty()) {
            log = a;
        } else {
            std::fprintf(stderr, "usage: dronecourse-replay LOG.csv [--set NAME=VALUE]... [--out FILE.csv]\n");
            return 2;
        }
    }
    if (log.empty()) {
        std::fprintf(stderr, "usage: dronecourse-replay LOG.csv [--set NAME=VALUE]... [--out FILE.csv]\n");
        return 2;
    }
    std::FILE* out = nullptr;
    if (!out_path.empty()) {
        out = std::fopen(out_path.c_str(), "w");
        if (out == nullptr) {
            std::fprintf(stderr, "dronecourse-replay: cannot write '%s'\n", out_path.c_str());
            return 2;
        }
    }
    replay::ReplayResult r;
    std::string error;
    const bool ok = replay::replay_estimator(log, sets, out, r, error);
    if (out) std::fclose(out);
    if (!ok) {
        std::fprintf(stderr, "dronecourse-replay: %s\n", error.c_str());
        return 2;
    }
    std::printf("replayed %ld rows: %ld estimates compared, %ld identical\n", r.rows, r.compared, r.identical);
    if (!r.first_difference.empty()) std::printf("first difference: %s\n", r.first_difference.c_str());
    return r.compared > 0 && r.identical == r.compared ? 0 : 1;
}
