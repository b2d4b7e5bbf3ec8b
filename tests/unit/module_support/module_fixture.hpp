#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/modules/flight_topics.hpp"
#include "firmware/modules/module_context.hpp"
#include "hal/clock.hpp"

namespace test_support {

// Mission time the test owns, as the simulator owns it in SITL.
struct ManualClock : hal::Clock {
    uint64_t now = 1000000;
    uint64_t now_us() const override { return now; }
    uint64_t profile_ns() const override { return now * 1000u; }
};

// What every module test needs: the topic set, a parameter registry and a clock.
struct ModuleFixture {
    modules::FlightTopics topics;
    core::ParamRegistry params;
    ManualClock clock;
    modules::ModuleContext context() { return {topics, params, clock}; }
};

}  // namespace test_support
