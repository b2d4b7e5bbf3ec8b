#pragma once
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sim_host/sitl/options.hpp"
#include "sim_host/sitl/referee.hpp"
#include "sim_host/sitl/run_result.hpp"
#include "sim_host/world/sim_config.hpp"
#include "sim_host/world/simulation.hpp"

namespace sitl {

// A run could not even start (an unknown or refused parameter, an unusable configuration): the
// user's mistake, exit status 2.
class SetupError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct RunSettings {
    Options options;
    uint64_t seed = 1;
    sim::SimConfig sim_config;
    std::vector<std::pair<std::string, std::string>> firmware_sets;
    std::FILE* pcap = nullptr;
    std::FILE* candump = nullptr;
    std::FILE* progress = nullptr;  // a line per phase as it starts and ends; null for none
};

// Flies one mission from power-on to its end (success, failure or time limit).
RunResult fly(const RunSettings& settings);

// The default time limit of a mission, in simulated seconds.
double default_time_limit_s(MissionKind mission);

// The console command that starts a mission.
const char* start_command(MissionKind mission);

// A firmware parameter's value by name; false when the firmware has no such parameter.
using ParamLookup = std::function<bool(const char* name, double& value)>;

// What the referee judges against, from the firmware's own parameters (waypoints TRJ_WP*,
// TRJ_WP_COUNT, POS_ACCEPT_RAD), so that it judges what the user configured.
RefereeConfig referee_config(const ParamLookup& param);

// The referee's view of one instant: the simulator's truth (no tracker: the caller adds what
// the firmware reports).
RefereeInput truth_input(const sim::Simulation& sim, bool armed);
// The same without the truck's fields, and those alone (see Referee::reads_truck).
RefereeInput truth_input_without_truck(const sim::Simulation& sim, bool armed);
void add_truck_truth(const sim::Simulation& sim, RefereeInput& in);

// Whether the cargo bed's centre projects inside the simulated camera's image, from the true
// pose and gimbal angles: the pointing alone, at any range (too near or too far for a detection
// still counts as in view, when the direction is right).
bool bed_in_view(const sim::Simulation& sim);

// The simulated camera's captures and detections since the last look, for the referee; a capture
// with the bed nearer than the camera's minimum range (0.3 m: on it, or as good as) is not counted.
class CameraWatch {
public:
    void fill(const sim::Simulation& sim, RefereeInput& in);

private:
    uint32_t captures_ = 0;
    uint32_t detections_ = 0;
};

}  // namespace sitl
