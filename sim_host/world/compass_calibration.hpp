#pragma once
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "sim_host/world/magnetometer_model.hpp"

namespace sim {

// What a compass calibration on the ground (rotating the vehicle through every attitude) finds
// for this airframe: the hard-iron offset, as the firmware's CAL_MAG_*OFF parameters. The
// simulated vehicle is flown calibrated, as a real one is; a --set of these parameters overrides
// it (a badly calibrated vehicle), and SIM_MAG_DIST models what no calibration removes.
inline std::vector<std::pair<std::string, std::string>> compass_calibration(const MagnetometerConfig& m) {
    const char* names[3] = {"CAL_MAG_XOFF", "CAL_MAG_YOFF", "CAL_MAG_ZOFF"};
    std::vector<std::pair<std::string, std::string>> sets;
    for (int i = 0; i < 3; ++i) {
        char value[32];
        std::snprintf(value, sizeof value, "%.6g", m.bias_gauss(i));
        sets.emplace_back(names[i], value);
    }
    return sets;
}

// The calibration first, then the user's own settings, which win.
inline std::vector<std::pair<std::string, std::string>> with_compass_calibration(
    const MagnetometerConfig& m, const std::vector<std::pair<std::string, std::string>>& user_sets) {
    std::vector<std::pair<std::string, std::string>> sets = compass_calibration(m);
    sets.insert(sets.end(), user_sets.begin(), user_sets.end());
    return sets;
}

}  // namespace sim
