#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "sim_host/world/sim_config.hpp"

namespace sim {

// One simulator parameter: the same columns as the firmware's core::ParamDef, so the SITL can
// list and set both through one namespace (every name here starts with SIM_ and has at most 16
// characters). get/set reach the SimConfig field it stands for.
struct SimParamDef {
    const char* name;
    float default_value;
    float min_value;
    float max_value;
    bool integer;
    const char* unit;
    const char* description;
    double (*get)(const SimConfig&);
    void (*set)(SimConfig&, double);
};

enum class SimParamResult { Ok,
                            UnknownName,
                            OutOfRange,
                            NotANumber,
                            NotAnInteger };

const SimParamDef* sim_param_table();
size_t sim_param_count();
const SimParamDef* find_sim_param(const char* name);  // nullptr when unknown

// Range-checked set of one field of config; nothing changes unless the result is Ok.
SimParamResult set_sim_param(SimConfig& config, const char* name, double value);
// Parses text (decimal, as for --set NAME=VALUE) then sets.
SimParamResult set_sim_param_from_text(SimConfig& config, const char* name, const char* text);
// A one-line reason for a refused set, naming the allowed range.
std::string explain_sim_param(SimParamResult result, const char* name, const char* text);

// A --set list split in one namespace: SIM_* names are set on config now, the rest are appended
// to firmware_sets (for the firmware after boot). False, with the reason in error, at the first
// refused simulator value.
bool split_sets(const std::vector<std::pair<std::string, std::string>>& sets, SimConfig& config,
                std::vector<std::pair<std::string, std::string>>& firmware_sets, std::string& error);

}  // namespace sim
