#pragma once
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace replay {

struct ReplayResult {
    long rows = 0;
    long compared = 0;             // rows with an estimate in the log
    long identical = 0;            // ... whose replayed attitude and position print exactly as logged
    std::string first_difference;  // where and what, empty when none
};

// Feeds the log's raw sensor columns, row by row (one row per firmware tick), to a fresh
// estimator task exactly as the sensors task hands them over (a sample when its timestamp is new,
// before the estimator runs), and compares what it publishes with the log's estimate columns.
// sets: the flight's --set list (SIM_* for the simulator's compass calibration, the rest for
// the firmware); out, when not null, receives the replayed estimates as CSV.
bool replay_estimator(const std::string& log_path, const std::vector<std::pair<std::string, std::string>>& sets,
                      std::FILE* out, ReplayResult& result, std::string& error);

}  // namespace replay
