#pragma once
#include "firmware/core/params.hpp"
#include "firmware/modules/flight_topics.hpp"
#include "hal/clock.hpp"

namespace modules {

// What every module is built from: it takes its own subscriptions and publications from the
// topics, adds its parameter table to the registry at init, and reads the time from the clock.
struct ModuleContext {
    FlightTopics& topics;
    core::ParamRegistry& params;
    const hal::Clock& clock;
};

}  // namespace modules
