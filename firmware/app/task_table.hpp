#pragma once
#include <cstddef>

#include "firmware/app/flight_app.hpp"

namespace app {

// Fills table with the vehicle's tasks bound to a; returns how many (0 when capacity is short).
size_t build_task_table(FlightApp& a, core::TaskDef* table, size_t capacity);

}  // namespace app
